# Helpers shared by tests of several modules (no project module dependency).
add_library(tbots_test_support STATIC jsonl.cpp)
target_include_directories(tbots_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(tbots_test_support PRIVATE tbots_flags)

tbots_test(support_test LABEL unit SOURCES jsonl_test.cpp DEPS tbots_test_support)
