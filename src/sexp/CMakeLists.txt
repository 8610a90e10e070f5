strider_add_library(sexp SOURCES sexp.cpp DEPS strider::common)
