# net: SimSpark's TCP framing (4-byte big-endian length). The only stage that sees Boost.Asio,
# and only in its .cpp files (public headers use pimpl).
strider_add_library(net
  SOURCES frame_decoder.cpp socket_io.cpp connection.cpp frame_server.cpp udp_command.cpp udp_sender.cpp
  DEPS strider::common
  PRIVATE_DEPS Boost::headers Threads::Threads)
