# The kernel accepts what the prover proves and rejects corrupted certificates, each with its own Rejection.
iinv_add_test(kernel_test SOURCES kernel_test.cpp LIBS iinv_driver iinv_codec)
