# pe_view: the viewer and renderer (window, PNG, video) of logged or live episodes.
add_library(pe_viewlib STATIC renderer.cpp video.cpp)
target_include_directories(pe_viewlib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_viewlib PUBLIC pe_logtools pe_beliefcode opencv::core opencv::imgproc opencv::videoio)

add_executable(pe_view main.cpp)
target_link_libraries(pe_view PRIVATE pe_viewlib opencv::highgui opencv::imgcodecs CLI11::CLI11)
install(TARGETS pe_view RUNTIME DESTINATION bin)
