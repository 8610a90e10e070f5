strider_add_library(protocol
  SOURCES perception_decoder.cpp perception_writer.cpp effector_writer.cpp effector_reader.cpp roboviz_draw.cpp
  DEPS strider::common strider::sexp)
