# mkt C++ plug-in: the Chialvo & Sundaresan (2013) modified kinetic theory for the
#
# This file is part of mkt (GPL-3.0-or-later: see LICENSE at the repository root).
# Debian build of OpenFOAM v1912.
#
# Builds three libraries from the same sources, one per Euler-Euler solver family:
#   libmktKineticTheoryModels.so          twoPhaseEulerFoam
#   libmktReactingKineticTheoryModels.so  reactingTwoPhaseEulerFoam
#   libmktMultiphaseKineticTheoryModels.so reactingMultiphaseEulerFoam
#                                         (multiphase/mktMultiphase.cmake)
# and the phaseAcceleration fvOption, libmktPhaseAcceleration.so (any solver).
# All are installed to <prefix>/lib (the project's setup uses prefix = platform/).
#
# Needs the OpenFOAM sources matching the installed binaries (apt-get source openfoam)
# for the headers: -DOPENFOAM_SRC=/path/to/openfoam-1912.200626. Flat include trees
# (symbolic links, as wmakeLnInclude makes them) are created under the build folder
# for only the folders needed.
#
# Builds as part of the top-level project (add_subdirectory) or on its own:
#   cmake -S src_cpp -B build-cpp -DOPENFOAM_SRC=... && cmake --build build-cpp -j2
cmake_minimum_required(VERSION 3.18)
if(NOT DEFINED PROJECT_NAME)
  project(mkt_openfoam LANGUAGES CXX)
endif()

set(OPENFOAM_SRC "$ENV{MKT_OPENFOAM_SRC}" CACHE PATH
    "OpenFOAM v1912 source tree matching the installed Debian binaries (apt-get source openfoam)")
if(NOT OPENFOAM_SRC OR NOT EXISTS "${OPENFOAM_SRC}/src/OpenFOAM/db/IOobject/IOobject.H")
  message(FATAL_ERROR
    "mkt: OPENFOAM_SRC='${OPENFOAM_SRC}' is not an OpenFOAM source tree.\n"
    "Run scripts/setup.sh or pass -DOPENFOAM_SRC=<folder from apt-get source openfoam>.")
endif()
set(OPENFOAM_LIBDIR "/usr/lib" CACHE PATH "folder of the installed OpenFOAM libraries")
if(NOT EXISTS "${OPENFOAM_LIBDIR}/libOpenFOAM.so")
  message(FATAL_ERROR "mkt: ${OPENFOAM_LIBDIR}/libOpenFOAM.so not found (install libopenfoam)")
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/mktLnInclude.cmake)

set(MKT_LNINCLUDE "${CMAKE_CURRENT_BINARY_DIR}/lnInclude")
set(S "${OPENFOAM_SRC}/src")
set(TPEF "${OPENFOAM_SRC}/applications/solvers/multiphase/twoPhaseEulerFoam")
set(REF "${S}/phaseSystemModels/reactingEulerFoam")

# ---- flat include trees ---------------------------------------------------------
# name -> source folder; each becomes ${MKT_LNINCLUDE}/<name>
set(_trees
  OpenFOAM                  "${S}/OpenFOAM"
  OSspecific                "${S}/OSspecific/POSIX"
  finiteVolume              "${S}/finiteVolume"
  meshTools                 "${S}/meshTools"
  compressibleTransport     "${S}/transportModels/compressible"
  basicThermo               "${S}/thermophysicalModels/basic"
  turbCompressible          "${S}/TurbulenceModels/compressible"
  turbTurbulenceModels      "${S}/TurbulenceModels/turbulenceModels"
  turbPhaseCompressible     "${S}/TurbulenceModels/phaseCompressible"
  # twoPhaseEulerFoam family
  tpefTwoPhaseSystem        "${TPEF}/twoPhaseSystem"
  tpefInterfacialModels     "${TPEF}/interfacialModels"
  tpefTurbulence            "${TPEF}/phaseCompressibleTurbulenceModels"
  # reactingTwoPhaseEulerFoam family
  refTwoPhaseSystem         "${REF}/reactingTwoPhaseEulerFoam/twoPhaseSystem"
  refPhaseSystems           "${REF}/phaseSystems"
  refInterfacialModels      "${REF}/interfacialModels"
  refInterfacialComposition "${REF}/interfacialCompositionModels"
  refFvPatchFields          "${REF}/derivedFvPatchFields"
  refTurbulence             "${REF}/reactingTwoPhaseEulerFoam/twoPhaseCompressibleTurbulenceModels"
  # this plug-in
  mkt                       "${CMAKE_CURRENT_SOURCE_DIR}/kineticTheoryModels"
)
list(LENGTH _trees _n)
math(EXPR _last "${_n} - 1")
foreach(_i RANGE 0 ${_last} 2)
  math(EXPR _j "${_i} + 1")
  list(GET _trees ${_i} _name)
  list(GET _trees ${_j} _dir)
  mkt_lninclude("${MKT_LNINCLUDE}/${_name}" "${_dir}")
endforeach()

# Include order as in the stock Make/options of each family's turbulence library,
# followed by wmake's defaults (the library's own lnInclude, then OpenFOAM, OSspecific).
set(_common_before
  ${MKT_LNINCLUDE}/finiteVolume
  ${MKT_LNINCLUDE}/meshTools
  ${MKT_LNINCLUDE}/compressibleTransport
  ${MKT_LNINCLUDE}/basicThermo
  ${S}/transportModels/incompressible/transportModel
  ${MKT_LNINCLUDE}/turbCompressible
  ${MKT_LNINCLUDE}/turbTurbulenceModels
  ${MKT_LNINCLUDE}/turbPhaseCompressible)
set(_common_after
  ${MKT_LNINCLUDE}/mkt
  ${MKT_LNINCLUDE}/OpenFOAM
  ${MKT_LNINCLUDE}/OSspecific)

set(MKT_INCLUDES_TPEF
  ${MKT_LNINCLUDE}/tpefTwoPhaseSystem
  ${MKT_LNINCLUDE}/tpefInterfacialModels
  ${_common_before}
  ${MKT_LNINCLUDE}/tpefTurbulence
  ${_common_after})
set(MKT_INCLUDES_REF
  ${MKT_LNINCLUDE}/refTwoPhaseSystem
  ${MKT_LNINCLUDE}/refPhaseSystems
  ${MKT_LNINCLUDE}/refInterfacialModels
  ${MKT_LNINCLUDE}/refInterfacialComposition
  ${MKT_LNINCLUDE}/refFvPatchFields
  ${_common_before}
  ${MKT_LNINCLUDE}/refTurbulence
  ${_common_after})

# ---- compile definitions and flags of the Debian build (wmake linux64Gcc Opt) ----
set(MKT_OF_DEFINITIONS OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository)
set(MKT_OF_OPTIONS
  -m64 -pthread -ftemplate-depth-100 -O3
  -Wall -Wextra -Wold-style-cast -Wnon-virtual-dtor -Wno-unused-parameter
  -Wno-invalid-offsetof -Wno-attributes -Wno-unknown-pragmas)

# ---- sources --------------------------------------------------------------------
set(MKT_KT "${CMAKE_CURRENT_SOURCE_DIR}/kineticTheoryModels")
set(MKT_SOURCES
  ${MKT_KT}/mktTools/mktKeywords.C
  ${MKT_KT}/ChialvoSundaresanCoeffs/ChialvoSundaresanCoeffs.C
  ${MKT_KT}/radialModel/ChialvoSundaresan/ChialvoSundaresanRadial.C
  ${MKT_KT}/radialModel/Torquato/TorquatoRadial.C
  ${MKT_KT}/viscosityModel/GarzoDufty/GarzoDuftyViscosity.C
  ${MKT_KT}/conductivityModel/GarzoDufty/GarzoDuftyConductivity.C
  ${MKT_KT}/granularPressureModel/GarzoDufty/GarzoDuftyPressure.C
  ${MKT_KT}/frictionalStressModel/none/noneFrictionalStress.C
  ${MKT_KT}/ChialvoSundaresanModel/ChialvoSundaresanModel.C
  ${MKT_KT}/interpolationSchemes/phasePressureSecant/phasePressureSecant.C
)


# Libraries of each family (as in the stock Make/options, plus the stock turbulence
# library that holds the run-time tables this plug-in adds to).
set(MKT_LIBS_COMMON finiteVolume fvOptions meshTools turbulenceModels
    compressibleTurbulenceModels OpenFOAM dl m)
set(MKT_LIBS_TPEF phaseCompressibleTurbulenceModels compressibleTwoPhaseSystem
    compressibleEulerianInterfacialModels compressibleTransportModels
    fluidThermophysicalModels specie incompressibleTransportModels)
set(MKT_LIBS_REF twoPhaseReactingTurbulenceModels reactingTwoPhaseSystem
    reactingPhaseSystem reactingEulerianInterfacialModels
    reactingEulerianInterfacialCompositionModels reactingEulerianFvPatchFields
    compressibleTransportModels fluidThermophysicalModels specie)

function(mkt_add_family target family_define includes libs)
  # the family guard (mktFamilyGuard.C), linked last so that its initialiser
  # runs before those of the family's stock libraries
  add_library(${target}Guard SHARED ${MKT_KT}/mktTools/mktFamilyGuard.C)
  target_compile_definitions(${target}Guard PRIVATE ${family_define})
  target_compile_options(${target}Guard PRIVATE -O2 -Wall -Wextra)
  target_link_options(${target}Guard PRIVATE -Wl,--no-undefined)
  install(TARGETS ${target}Guard LIBRARY DESTINATION lib COMPONENT mktPlugin)

  add_library(${target} SHARED ${MKT_SOURCES})
  target_include_directories(${target} PRIVATE ${includes})
  target_compile_definitions(${target} PRIVATE ${MKT_OF_DEFINITIONS} ${family_define})
  target_compile_options(${target} PRIVATE ${MKT_OF_OPTIONS})
  set_target_properties(${target} PROPERTIES
    CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
    INSTALL_RPATH "\$ORIGIN;${OPENFOAM_LIBDIR}")
  set(_l "")
  foreach(_lib ${libs} ${MKT_LIBS_COMMON})
    list(APPEND _l "-l${_lib}")
  endforeach()
  target_link_options(${target} PRIVATE -L${OPENFOAM_LIBDIR} -Wl,--no-undefined
                      -Wl,--add-needed -Wl,--no-as-needed)
  # the guard last: the dynamic linker's depth-first sort then initialises it
  # before the family's stock libraries (checked by tests/test_cpp_build.py)
  target_link_libraries(${target} PRIVATE ${_l} ${target}Guard)
  install(TARGETS ${target} LIBRARY DESTINATION lib COMPONENT mktPlugin)
endfunction()

mkt_add_family(mktKineticTheoryModels MKT_FAMILY_TWOPHASEEULERFOAM=1
               "${MKT_INCLUDES_TPEF}" "${MKT_LIBS_TPEF}")
mkt_add_family(mktReactingKineticTheoryModels MKT_FAMILY_REACTINGTWOPHASEEULERFOAM=1
               "${MKT_INCLUDES_REF}" "${MKT_LIBS_REF}")

# ---- the phaseAcceleration fvOption (a body force alpha rho a; the inclinedChute
# tutorial) --------------------------------------------------------------------
# Uses no class of either solver family: one library for both.
set(MKT_FVOPTIONS "${CMAKE_CURRENT_SOURCE_DIR}/fvOptions")
add_library(mktPhaseAcceleration SHARED
  ${MKT_FVOPTIONS}/phaseAccelerationSource/phaseAccelerationSource.C)
target_include_directories(mktPhaseAcceleration PRIVATE
  ${MKT_FVOPTIONS}/phaseAccelerationSource
  ${MKT_LNINCLUDE}/finiteVolume
  ${MKT_LNINCLUDE}/meshTools
  ${MKT_LNINCLUDE}/OpenFOAM
  ${MKT_LNINCLUDE}/OSspecific)
target_compile_definitions(mktPhaseAcceleration PRIVATE ${MKT_OF_DEFINITIONS})
target_compile_options(mktPhaseAcceleration PRIVATE ${MKT_OF_OPTIONS})
set_target_properties(mktPhaseAcceleration PROPERTIES
  CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  INSTALL_RPATH "\$ORIGIN;${OPENFOAM_LIBDIR}")
target_link_options(mktPhaseAcceleration PRIVATE -L${OPENFOAM_LIBDIR} -Wl,--no-undefined)
target_link_libraries(mktPhaseAcceleration PRIVATE
  -lfiniteVolume -lfvOptions -lmeshTools -lOpenFOAM -lPstream)
install(TARGETS mktPhaseAcceleration LIBRARY DESTINATION lib COMPONENT mktPlugin)

add_subdirectory(applications)

# the reactingMultiphaseEulerFoam family (N phases): libmktMultiphaseKineticTheoryModels.so
include(${CMAKE_CURRENT_SOURCE_DIR}/multiphase/mktMultiphase.cmake)
