# tbots-render: SVG picture and HTML replay of one match trace.
add_executable(tbots-render main.cpp)
target_link_libraries(tbots-render PRIVATE tbots_render tbots_protocol)
