# The architecture rules of docs/architecture.md ("Rules a test enforces").
seaway_add_test(test_no_copies LABEL unit SOURCES test_no_copies.cpp)
