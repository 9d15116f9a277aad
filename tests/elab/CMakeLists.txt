# Unit tests of elaboration: the model each declaration becomes, and which errors broken input causes.
iinv_add_test(elab_test SOURCES elaborate_test.cpp LIBS iinv_elab)
iinv_add_test(release_items_test SOURCES release_items_test.cpp LIBS iinv_elab)
