tbots_test(render_test LABEL unit SOURCES render_test.cpp map_picture_test.cpp DEPS tbots_render pugixml::pugixml)
# The HTML replay in headless Chromium (skipped when chromium is not installed).
tbots_test(render_chromium_test LABEL integration SOURCES render_chromium_test.cpp DEPS tbots_render)
