# mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM v1912 (Debian build)
#
# This file is part of mkt (GPL-3.0-or-later: see LICENSE at the repository root).
cmake_minimum_required(VERSION 3.18)
project(mkt LANGUAGES CXX)

# OpenFOAM plug-in libraries and the closure-evaluation applications (src_cpp/)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src_cpp/CMakeLists.txt")
  add_subdirectory(src_cpp)
endif()

# LIGGGHTS driver with the cure for Debian's triclinic-box bug (dem_calibration/engine/)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/dem_calibration/engine/CMakeLists.txt")
  add_subdirectory(dem_calibration/engine)
endif()
