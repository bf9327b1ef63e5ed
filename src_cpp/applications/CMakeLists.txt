# mkt verification applications, one per Euler-Euler solver family:
#
# This file is part of mkt (GPL-3.0-or-later: see LICENSE at the repository root).
#   mktEvaluateClosures          twoPhaseEulerFoam family (stock models from
#                                libphaseCompressibleTurbulenceModels, plug-in
#                                libmktKineticTheoryModels)
#   mktReactingEvaluateClosures  reactingTwoPhaseEulerFoam family (stock models from
#                                libtwoPhaseReactingTurbulenceModels, plug-in
#                                libmktReactingKineticTheoryModels)
# Installed to <prefix>/bin. Used by `mkt verify` (python/mkt/verify.py).
#
# Included from src_cpp/CMakeLists.txt (add_subdirectory(applications)); reuses its
# flat include trees (MKT_INCLUDES_TPEF/REF), flags (MKT_OF_DEFINITIONS/OPTIONS) and
# library lists (MKT_LIBS_*).

set(MKT_APP_SRC "${CMAKE_CURRENT_SOURCE_DIR}")

function(mkt_add_evaluator target family_define includes libs plugin)
  add_executable(${target} ${MKT_APP_SRC}/mktEvaluateClosures/mktEvaluateClosures.C)
  target_include_directories(${target} PRIVATE ${includes})
  target_compile_definitions(${target} PRIVATE ${MKT_OF_DEFINITIONS} ${family_define})
  target_compile_options(${target} PRIVATE ${MKT_OF_OPTIONS})
  set_target_properties(${target} PROPERTIES
    CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
    BUILD_RPATH "${CMAKE_CURRENT_BINARY_DIR}/..;${OPENFOAM_LIBDIR}"
    INSTALL_RPATH "\$ORIGIN/../lib;${OPENFOAM_LIBDIR}")
  set(_l "")
  foreach(_lib ${libs} ${MKT_LIBS_COMMON} Pstream)
    list(APPEND _l "-l${_lib}")
  endforeach()
  # --no-as-needed: the stock turbulence library must be loaded for its run-time
  # selection tables even though no symbol of it may be referenced directly
  target_link_options(${target} PRIVATE -L${OPENFOAM_LIBDIR} -Wl,--no-as-needed)
  if(plugin AND TARGET ${plugin})
    target_compile_definitions(${target} PRIVATE MKT_WITH_PLUGIN=1)
    target_link_libraries(${target} PRIVATE ${plugin})
  endif()
  target_link_libraries(${target} PRIVATE ${_l})
  install(TARGETS ${target} RUNTIME DESTINATION bin)
endfunction()

mkt_add_evaluator(mktEvaluateClosures MKT_FAMILY_TWOPHASEEULERFOAM=1
                  "${MKT_INCLUDES_TPEF}" "${MKT_LIBS_TPEF}" mktKineticTheoryModels)
mkt_add_evaluator(mktReactingEvaluateClosures MKT_FAMILY_REACTINGTWOPHASEEULERFOAM=1
                  "${MKT_INCLUDES_REF}" "${MKT_LIBS_REF}" mktReactingKineticTheoryModels)
