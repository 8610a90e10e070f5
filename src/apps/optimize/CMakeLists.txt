add_executable(strider-optimize main.cpp)
target_link_libraries(strider-optimize PRIVATE strider::learn)
