# Pictures of a match (SVG, HTML replay) from a tbots-sim trace, and the small JSON reader the tools share.
tbots_module(render
  SOURCES
    json.cpp
    map_picture.cpp
    picture.cpp
    svg_parts.cpp
    trace.cpp
  DEPS tbots_core tbots_team)
