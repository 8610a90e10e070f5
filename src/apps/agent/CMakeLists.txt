# strider-agent: the agent library's session (src/agent) behind a command line.
add_executable(strider-agent main.cpp)
target_link_libraries(strider-agent PRIVATE strider::agent Boost::program_options)
