# Unit tests of the driver: exit codes, input expansion, and one program decided end to end in process.
iinv_add_test(driver_test SOURCES driver_test.cpp LIBS iinv_driver)
iinv_add_test(decide_in_parallel_test SOURCES decide_in_parallel_test.cpp LIBS iinv_driver iinv_codec)
