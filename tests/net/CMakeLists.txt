# net: the framer alone, then client and server against scripted loopback peers.
strider_add_test(net
  SOURCES test_frame_decoder.cpp test_connection.cpp test_frame_server.cpp test_net_alloc.cpp
  DEPS strider::net Threads::Threads strider::test_allocation_counter
  TIMEOUT 60)
# libFuzzer (clang, -DSTRIDER_FUZZ=ON); seeds in tests/fuzz/seeds/framer/. The decoder's source is
# compiled into the fuzzer itself so that libFuzzer's coverage instrumentation sees it.
strider_add_fuzzer(framer SOURCES fuzz_framer.cpp ${PROJECT_SOURCE_DIR}/src/net/frame_decoder.cpp
                   DEPS strider::common)
# The steering listener (UDP) with loopback datagrams; its own binary for the allocation counter.
strider_add_test(udp_command
  SOURCES test_udp_command.cpp
  DEPS strider::net Threads::Threads strider::test_allocation_counter
  TIMEOUT 60)
