pitchx_test(trace_columns SOURCES test_columns.c LIBS pitchx_trace)
