# net: the framer alone, then client and server against scripted loopback peers.
strider_add_test(net
  SOURCES test_frame_decoder.cpp test_connection.cpp test_frame_server.cpp
  DEPS strider::net Threads::Threads
  TIMEOUT 60)
# The steering listener (UDP) with loopback datagrams; its own binary for the allocation counter.
strider_add_test(udp_command
  SOURCES test_udp_command.cpp ../policy/alloc_counter.cpp
  DEPS strider::net Threads::Threads
  TIMEOUT 60)
