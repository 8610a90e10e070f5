strider_add_library(protocol
  SOURCES perception_decoder.cpp perception_writer.cpp effector_writer.cpp effector_reader.cpp
  DEPS strider::common strider::sexp)
if(STRIDER_FUZZ)
  # Coverage and sanitizers inside the library too, so the fuzzers explore (and check) its code.
  target_compile_options(strider_protocol PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(strider_protocol INTERFACE -fsanitize=address,undefined)
endif()
