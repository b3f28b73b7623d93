# Debian's per-module OpenCV packages (libopencv-core-dev, ...) ship no OpenCVConfig.cmake (that
# comes only with the libopencv-dev meta package and all its modules), so find each module we use.
find_path(PE_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs highgui videoio)
  find_library(PE_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(opencv::${module} UNKNOWN IMPORTED)
  set_target_properties(opencv::${module} PROPERTIES
    IMPORTED_LOCATION ${PE_OPENCV_${module}_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${PE_OPENCV_INCLUDE_DIR})
endforeach()
