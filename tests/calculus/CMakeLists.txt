# Unit tests of the calculus: demand laws, provides, covers and signatures, channels, the covering bound.
iinv_add_test(calculus_test SOURCES calculus_test.cpp covering_test.cpp signature_cover_test.cpp priced_covers_test.cpp cover_memo_test.cpp LIBS iinv_calculus)
target_include_directories(calculus_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
