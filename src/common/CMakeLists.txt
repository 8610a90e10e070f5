strider_add_library(common SOURCES common.cpp DEPS Eigen3::Eigen)
