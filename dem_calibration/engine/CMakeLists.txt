# mkt-liggghts: LIGGGHTS 3.8.0 driver with the cure for Debian's triclinic-box bug.
#
# This file is part of mkt (GPL-3.0-or-later: see LICENSE at the repository root).
# Builds either as part of the top-level project (add_subdirectory) or on its own:
#   cmake -S dem_calibration/engine -B build-dem && cmake --build build-dem
cmake_minimum_required(VERSION 3.18)
if(NOT DEFINED PROJECT_NAME)
  project(mkt_liggghts LANGUAGES CXX)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h domain.h
          PATHS /usr/include/liggghts /usr/local/include/liggghts
          PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
  message(WARNING "LIGGGHTS headers/library not found (install libliggghts-dev): "
                  "mkt-liggghts is not built")
  return()
endif()

add_executable(mkt-liggghts mkt_liggghts.cpp)
target_include_directories(mkt-liggghts PRIVATE ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(mkt-liggghts PRIVATE ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
target_compile_definitions(mkt-liggghts PRIVATE MKT_LIGGGHTS_DRIVER_VERSION="1.0")
set_target_properties(mkt-liggghts PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON)
target_compile_options(mkt-liggghts PRIVATE -O2 -Wall)
target_link_options(mkt-liggghts PRIVATE -Wl,--no-undefined)
install(TARGETS mkt-liggghts RUNTIME DESTINATION bin COMPONENT dem)
