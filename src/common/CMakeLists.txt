strider_add_library(common SOURCES common.cpp params.cpp DEPS Eigen3::Eigen PRIVATE_DEPS yaml-cpp)
