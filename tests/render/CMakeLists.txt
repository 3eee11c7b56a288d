tbots_test(render_test LABEL unit SOURCES render_test.cpp DEPS tbots_render pugixml::pugixml)
