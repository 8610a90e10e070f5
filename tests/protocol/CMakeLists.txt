strider_add_test(protocol
  SOURCES test_decoder.cpp test_perception_writer.cpp test_effectors.cpp test_roboviz_draw.cpp
  DEPS strider::protocol strider::test_allocation_counter)

if(STRIDER_TESTS AND TARGET strider-dump)
  # The dump over a recorded capture (every line decodes, exit 0), and over a file with one
  # malformed line among good ones (reported, exit 1). run_dump.cmake checks status and summary.
  add_test(NAME strider_dump_capture
    COMMAND ${CMAKE_COMMAND} -DDUMP=$<TARGET_FILE:strider-dump>
            -DINPUT=${STRIDER_SHARED_DIR}/simspark/captures/perception_50_type4_toes.txt
            -DEXPECT_STATUS=0 "-DEXPECT_SUMMARY=read 50, decoded 50, failed 0"
            -DEXPECT_JSON_LINES=50
            -P ${PROJECT_SOURCE_DIR}/tests/protocol/run_dump.cmake)
  add_test(NAME strider_dump_malformed
    COMMAND ${CMAKE_COMMAND} -DDUMP=$<TARGET_FILE:strider-dump>
            -DINPUT=${PROJECT_SOURCE_DIR}/tests/protocol/data/dump_malformed.txt
            -DEXPECT_STATUS=1 "-DEXPECT_SUMMARY=read 4, decoded 2, failed 2"
            -DEXPECT_JSON_LINES=2 "-DEXPECT_STDERR=line 3: message ends inside a list"
            -P ${PROJECT_SOURCE_DIR}/tests/protocol/run_dump.cmake)
endif()

# Fuzzers (clang, -DSTRIDER_FUZZ=ON); seeds in tests/fuzz/seeds/{perception,sexp}/.
strider_add_fuzzer(perception SOURCES fuzz_perception.cpp DEPS strider::protocol)
strider_add_fuzzer(sexp SOURCES fuzz_sexp.cpp DEPS strider::sexp)

# Benchmark: bench_decode (Release build; scripts/bench.sh runs it).
strider_add_benchmark(decode SOURCES bench_decode.cpp
  DEPS strider::protocol strider::test_allocation_counter)
