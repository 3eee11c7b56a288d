# Message structs <-> XML text (robot, simulator and viewer sides) and the Lab/Grid/Parameters files.
# pugixml stays private to this module.
tbots_module(protocol
  SOURCES
    actions_codec.cpp
    file_text.cpp
    grid_file.cpp
    lab_file.cpp
    measures_codec.cpp
    canonical_layout.cpp
    nul_and_say.cpp
    number_format.cpp
    parameters_file.cpp
    parameters_xml.cpp
    registration_codec.cpp
    reply_codec.cpp
    viewer_codec.cpp
    xml_access.cpp
  DEPS tbots_core
  PRIVATE_DEPS ${TBOTS_PUGIXML})
