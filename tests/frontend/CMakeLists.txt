# The front end (src/frontend): programs loaded with their syntax and names, and the editor's workspace that
# re-parses only what an edit changed.
iinv_add_test(frontend_test SOURCES program_test.cpp workspace_test.cpp LIBS iinv_frontend)
