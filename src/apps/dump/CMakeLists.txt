add_executable(strider-dump main.cpp)
target_link_libraries(strider-dump PRIVATE strider::protocol)

# Its ctest tests are in tests/protocol/CMakeLists.txt.
