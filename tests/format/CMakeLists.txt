# The formatter: hand-derived layouts, idempotence, and that every spec of the repository (and of the external
# conformance suite, where it exists) keeps its tokens, its diagnostics and its verdicts once formatted.
iinv_add_test(format_test SOURCES layout_test.cpp corpus_test.cpp
  LIBS iinv_format iinv_driver iinv_codec nlohmann_json::nlohmann_json)
