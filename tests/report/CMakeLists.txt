# Unit tests of the renderings: text wrapping, and the JSON and SARIF reports of a program worked by hand.
iinv_add_test(report_test SOURCES wrap_test.cpp machine_report_test.cpp output_test.cpp LIBS iinv_report)
