# net: the framer alone, then client and server against scripted loopback peers.
strider_add_test(net
  SOURCES test_frame_decoder.cpp test_connection.cpp test_frame_server.cpp
  DEPS strider::net Threads::Threads
  TIMEOUT 60)
