# SPDX-License-Identifier: MIT
# libiwsim: the deterministic world behind a C API. Built once as objects, then as a shared
# library (installed, what consumers link) and a static one (firmware tests and the project's
# own tools link it, so nothing depends on a library path at run time).
# Two parts with homes of their own, which the project's other programs use too: the XML reader
# (xml/: iwxml/xml_doc.hpp, compiled into libiwsim) and the plane geometry (geometry/, headers).
add_library(iwgeom INTERFACE)
target_include_directories(iwgeom INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/geometry/include)
target_link_libraries(iwgeom INTERFACE Eigen3::Eigen)
add_library(iwxml_objects OBJECT xml/xml_doc.cpp)
set_target_properties(iwxml_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(iwxml_objects PRIVATE ${IWSIM_FP_FLAGS})
target_include_directories(iwxml_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/xml/include
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iwxml_objects PRIVATE pugixml::static)

set(IWSIM_SOURCES
  src/map.cpp
  src/sensor_model.cpp
  src/robot_def.cpp
  src/spatial_index.cpp
  src/collide.cpp
  src/world.cpp
  src/world_step.cpp
  src/sensor_scan.cpp
  src/lane_pool.cpp
  src/scan_avx2.cpp
  src/scan_avx512.cpp
  src/world_state_io.cpp
  src/rng.cpp
  src/scenario.cpp
  src/step_pool.cpp)

add_library(iwsim_objects OBJECT ${IWSIM_SOURCES})
set_target_properties(iwsim_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(iwsim_objects PRIVATE ${IWSIM_FP_FLAGS})
# The step is the hot path of every user: -O3 where the build optimises (measured about 2% on
# crowd-1000; the cross-build test already requires -O3 to give the same hashes).
target_compile_options(iwsim_objects PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
target_compile_definitions(iwsim_objects PRIVATE IWSIM_BUILDING)
target_include_directories(iwsim_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(iwsim_objects PRIVATE iwgeom pugixml::static)
target_include_directories(iwsim_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/xml/include)

add_library(iwsim SHARED $<TARGET_OBJECTS:iwsim_objects> $<TARGET_OBJECTS:iwxml_objects>)
add_library(iwsim_static STATIC $<TARGET_OBJECTS:iwsim_objects> $<TARGET_OBJECTS:iwxml_objects>)
set_target_properties(iwsim PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(iwsim_static PROPERTIES OUTPUT_NAME iwsim)
foreach(t iwsim iwsim_static)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PRIVATE pugixml::static)
endforeach()
# A C program links the static library with the C compiler: name the C++ runtime it needs (and
# the threads a step may run on).
find_package(Threads REQUIRED)
target_link_libraries(iwsim PRIVATE Threads::Threads)
target_link_libraries(iwsim_static INTERFACE m stdc++ Threads::Threads)
add_library(iwsim::iwsim ALIAS iwsim)
add_library(iwsim::iwsim_static ALIAS iwsim_static)

# The XML reader for the project's programs (the world server's datagrams): its objects are in
# libiwsim's static library. Not installed.
add_library(iwxml INTERFACE)
target_include_directories(iwxml INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/xml/include)
target_link_libraries(iwxml INTERFACE iwsim_static pugixml::static)

# libiwsim's private headers, for its white-box tests only (tests/): no library or program
# outside libiwsim/ includes src/.
add_library(iwsim_internal INTERFACE)
target_include_directories(iwsim_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(iwsim_internal INTERFACE iwsim_static iwgeom iwxml)

# ---- install: library, headers, CMake package, pkg-config file ----
include(CMakePackageConfigHelpers)
install(TARGETS iwsim iwsim_static EXPORT iwsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/iwsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
configure_package_config_file(iwsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/iwsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/iwsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/iwsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/iwsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/iwsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/iwsim)
# iwsim.pc finds its prefix relative to itself, so an installed tree can be moved.
file(RELATIVE_PATH IWSIM_PC_UP /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(iwsim.pc.in ${CMAKE_CURRENT_BINARY_DIR}/iwsim.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/iwsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
