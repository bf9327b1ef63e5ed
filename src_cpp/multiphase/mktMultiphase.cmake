# The reactingMultiphaseEulerFoam family of the plug-in (N phases):
#   libmktMultiphaseKineticTheoryModels.so
#
# This file is part of mkt (GPL-3.0-or-later: see LICENSE at the repository root).
#
# Included at the end of src_cpp/CMakeLists.txt; uses its flat include trees
# (mkt_lninclude, MKT_LNINCLUDE), flags (MKT_OF_DEFINITIONS/OPTIONS) and the
# common library list (MKT_LIBS_COMMON).
#
# The N-phase solver's stock turbulence library (libmultiphaseReactingTurbulenceModels)
# has no kinetic theory: the base classes and the stock sub-models of the five
# sub-model families (radial, viscosity, conductivity, granularPressure,
# frictionalStress) are compiled here from the reacting two-phase family's
# sources in the OpenFOAM tree (they use only phaseModel, which both reacting
# families share, from libreactingPhaseSystem). Not compiled: kineticTheoryModel
# itself and the JohnsonJackson wall boundary conditions (they need twoPhaseSystem).
set(MKT_MP_DIR "${CMAKE_CURRENT_LIST_DIR}")
set(_mp_ref "${OPENFOAM_SRC}/src/phaseSystemModels/reactingEulerFoam")
set(_mp_kt "${_mp_ref}/reactingTwoPhaseEulerFoam/twoPhaseCompressibleTurbulenceModels/kineticTheoryModels")

mkt_lninclude("${MKT_LNINCLUDE}/rmefMultiphaseSystem"
              "${_mp_ref}/reactingMultiphaseEulerFoam/multiphaseSystem")
mkt_lninclude("${MKT_LNINCLUDE}/rmefKineticTheory" "${_mp_kt}")
mkt_lninclude("${MKT_LNINCLUDE}/rmefMultiphase" "${MKT_MP_DIR}")

# Include order of the stock multiphaseCompressibleTurbulenceModels Make/options
# (no twoPhaseSystem folder anywhere on the path)
set(MKT_INCLUDES_RMEF
  ${MKT_LNINCLUDE}/rmefMultiphaseSystem
  ${MKT_LNINCLUDE}/refPhaseSystems
  ${MKT_LNINCLUDE}/refInterfacialModels
  ${MKT_LNINCLUDE}/refInterfacialComposition
  ${MKT_LNINCLUDE}/refFvPatchFields
  ${MKT_LNINCLUDE}/finiteVolume
  ${MKT_LNINCLUDE}/meshTools
  ${MKT_LNINCLUDE}/compressibleTransport
  ${MKT_LNINCLUDE}/basicThermo
  ${S}/transportModels/incompressible/transportModel
  ${MKT_LNINCLUDE}/turbCompressible
  ${MKT_LNINCLUDE}/turbTurbulenceModels
  ${MKT_LNINCLUDE}/turbPhaseCompressible
  ${MKT_LNINCLUDE}/rmefKineticTheory
  ${MKT_LNINCLUDE}/rmefMultiphase
  ${MKT_LNINCLUDE}/mkt
  ${MKT_LNINCLUDE}/OpenFOAM
  ${MKT_LNINCLUDE}/OSspecific)

set(MKT_LIBS_RMEF multiphaseReactingTurbulenceModels reactingMultiphaseSystem
    reactingPhaseSystem reactingEulerianInterfacialModels
    reactingEulerianInterfacialCompositionModels reactingEulerianFvPatchFields
    compressibleTransportModels fluidThermophysicalModels specie)

# The stock kinetic-theory sub-models (as listed in the reacting two-phase
# family's Make/files)
set(MKT_MP_STOCK_SOURCES
  ${_mp_kt}/viscosityModel/viscosityModel/viscosityModel.C
  ${_mp_kt}/viscosityModel/viscosityModel/newViscosityModel.C
  ${_mp_kt}/viscosityModel/Gidaspow/GidaspowViscosity.C
  ${_mp_kt}/viscosityModel/Syamlal/SyamlalViscosity.C
  ${_mp_kt}/viscosityModel/HrenyaSinclair/HrenyaSinclairViscosity.C
  ${_mp_kt}/viscosityModel/none/noneViscosity.C
  ${_mp_kt}/conductivityModel/conductivityModel/conductivityModel.C
  ${_mp_kt}/conductivityModel/conductivityModel/newConductivityModel.C
  ${_mp_kt}/conductivityModel/Gidaspow/GidaspowConductivity.C
  ${_mp_kt}/conductivityModel/Syamlal/SyamlalConductivity.C
  ${_mp_kt}/conductivityModel/HrenyaSinclair/HrenyaSinclairConductivity.C
  ${_mp_kt}/radialModel/radialModel/radialModel.C
  ${_mp_kt}/radialModel/radialModel/newRadialModel.C
  ${_mp_kt}/radialModel/CarnahanStarling/CarnahanStarlingRadial.C
  ${_mp_kt}/radialModel/LunSavage/LunSavageRadial.C
  ${_mp_kt}/radialModel/SinclairJackson/SinclairJacksonRadial.C
  ${_mp_kt}/granularPressureModel/granularPressureModel/granularPressureModel.C
  ${_mp_kt}/granularPressureModel/granularPressureModel/newGranularPressureModel.C
  ${_mp_kt}/granularPressureModel/Lun/LunPressure.C
  ${_mp_kt}/granularPressureModel/SyamlalRogersOBrien/SyamlalRogersOBrienPressure.C
  ${_mp_kt}/frictionalStressModel/frictionalStressModel/frictionalStressModel.C
  ${_mp_kt}/frictionalStressModel/frictionalStressModel/newFrictionalStressModel.C
  ${_mp_kt}/frictionalStressModel/JohnsonJackson/JohnsonJacksonFrictionalStress.C
  ${_mp_kt}/frictionalStressModel/Schaeffer/SchaefferFrictionalStress.C
  ${_mp_kt}/frictionalStressModel/JohnsonJacksonSchaeffer/JohnsonJacksonSchaefferFrictionalStress.C
)
set(MKT_MP_SOURCES
  ${MKT_MP_DIR}/mktContinuousPhase.C
  ${MKT_MP_DIR}/dragModels/SyamlalSolidSolid/SyamlalSolidSolid.C
  ${MKT_MP_DIR}/dragModels/GidaspowErgunWenYuSummed/GidaspowErgunWenYuSummed.C
  ${MKT_MP_DIR}/frictionalStressModels/JohnsonJacksonSummed/JohnsonJacksonSummedFrictionalStress.C
)

# the project's shared sources (MKT_SOURCES, built with
# MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM) and the family guard, as for the
# other two families (mkt_add_family in src_cpp/CMakeLists.txt)
set(_mp_target mktMultiphaseKineticTheoryModels)
set(_mp_srcs ${MKT_MP_SOURCES} ${MKT_SOURCES} ${MKT_MP_STOCK_SOURCES})

add_library(${_mp_target}Guard SHARED ${MKT_KT}/mktTools/mktFamilyGuard.C)
target_compile_definitions(${_mp_target}Guard PRIVATE
  MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM=1)
target_compile_options(${_mp_target}Guard PRIVATE -O2 -Wall -Wextra)
target_link_options(${_mp_target}Guard PRIVATE -Wl,--no-undefined)
install(TARGETS ${_mp_target}Guard LIBRARY DESTINATION lib COMPONENT mktPlugin)

add_library(${_mp_target} SHARED ${_mp_srcs})
target_include_directories(${_mp_target} PRIVATE ${MKT_INCLUDES_RMEF})
target_compile_definitions(${_mp_target} PRIVATE ${MKT_OF_DEFINITIONS}
  MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM=1)
target_compile_options(${_mp_target} PRIVATE ${MKT_OF_OPTIONS})
set_target_properties(${_mp_target} PROPERTIES
  CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  INSTALL_RPATH "\$ORIGIN;${OPENFOAM_LIBDIR}")
set(_l "")
foreach(_lib ${MKT_LIBS_RMEF} ${MKT_LIBS_COMMON})
  list(APPEND _l "-l${_lib}")
endforeach()
target_link_options(${_mp_target} PRIVATE -L${OPENFOAM_LIBDIR} -Wl,--no-undefined
                    -Wl,--add-needed -Wl,--no-as-needed)
# the guard last (see mkt_add_family in src_cpp/CMakeLists.txt)
target_link_libraries(${_mp_target} PRIVATE ${_l} ${_mp_target}Guard)
install(TARGETS ${_mp_target} LIBRARY DESTINATION lib COMPONENT mktPlugin)

# The closure evaluator of this family (mkt verify --family multiphase), made by
# mkt_add_evaluator of src_cpp/applications/CMakeLists.txt
set(MKT_APP_SRC "${CMAKE_CURRENT_LIST_DIR}/../applications")
mkt_add_evaluator(mktMultiphaseEvaluateClosures MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM=1
                  "${MKT_INCLUDES_RMEF}" "${MKT_LIBS_RMEF}" ${_mp_target})
