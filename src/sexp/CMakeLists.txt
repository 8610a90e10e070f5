strider_add_library(sexp SOURCES sexp.cpp DEPS strider::common)
if(STRIDER_FUZZ)
  # Coverage and sanitizers inside the library too, so the fuzzers explore (and check) its code.
  target_compile_options(strider_sexp PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(strider_sexp INTERFACE -fsanitize=address,undefined)
endif()
