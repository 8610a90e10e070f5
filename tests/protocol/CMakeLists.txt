set(strider_protocol_test_support ${PROJECT_SOURCE_DIR}/tests/sexp)
strider_add_test(protocol
  SOURCES test_decoder.cpp test_perception_writer.cpp test_effectors.cpp
          ${strider_protocol_test_support}/alloc_counter.cpp
  DEPS strider::protocol)
if(TARGET test_protocol)
  target_include_directories(test_protocol PRIVATE ${strider_protocol_test_support})
endif()
