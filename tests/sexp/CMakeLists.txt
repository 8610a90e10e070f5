strider_add_test(sexp SOURCES test_reader.cpp test_writer.cpp DEPS strider::sexp strider::test_allocation_counter)
