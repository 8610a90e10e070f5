strider_add_test(sexp SOURCES test_reader.cpp test_writer.cpp alloc_counter.cpp DEPS strider::sexp)
