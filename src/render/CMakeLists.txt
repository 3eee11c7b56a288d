# Pictures of a match (SVG, HTML replay) from a tbots-sim trace, and the small JSON reader the tools share.
tbots_module(render
  SOURCES
    json.cpp
    picture.cpp
    trace.cpp
  DEPS tbots_core tbots_team)
