tbots_test(protocol_test LABEL unit
  SOURCES
    actions_codec_test.cpp
    lab_file_test.cpp
    measures_codec_test.cpp
    canonical_layout_test.cpp
    number_format_test.cpp
    parameters_file_test.cpp
    recordings_test.cpp
    registration_codec_test.cpp
    reply_codec_test.cpp
    robustness_test.cpp
    viewer_codec_test.cpp
  DEPS tbots_protocol tbots_test_support)
