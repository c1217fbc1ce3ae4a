cmake_minimum_required(VERSION 3.18)
project(csph VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 14)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O3 -march=x86-64-v2 -DNDEBUG")

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

file(GLOB_RECURSE CSPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.c)

# One library per spatial dimension, from the same sources (include/csph/dim.h): the 2-D build
# (planar and axisymmetric, csph) and the 3-D Cartesian build (csph3d).
function(csph_build lib exe dim)
  add_library(${lib} ${CSPH_SOURCES})
  target_compile_definitions(${lib} PUBLIC CSPH_DIM=${dim})
  target_include_directories(${lib} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
    PRIVATE ${METIS_INCLUDE_DIR})
  target_link_libraries(${lib} PUBLIC PkgConfig::PETSC PkgConfig::HDF5 MPI::MPI_C ${METIS_LIBRARY} m)
  target_compile_options(${lib} PRIVATE -Wall -Wextra)
  add_executable(${exe}_exe src/main.c)
  set_target_properties(${exe}_exe PROPERTIES OUTPUT_NAME ${exe})
  target_link_libraries(${exe}_exe PRIVATE ${lib})
  target_compile_options(${exe}_exe PRIVATE -Wall -Wextra)
endfunction()
csph_build(csph csph 2)
option(CSPH_BUILD_3D "Also build csph3d, the 3-D Cartesian build of the same sources" ON)
if(CSPH_BUILD_3D)
  csph_build(csph3d csph3d 3)
endif()

include(GNUInstallDirs)
set(CSPH_INSTALL_TARGETS csph csph_exe)
if(CSPH_BUILD_3D)
  list(APPEND CSPH_INSTALL_TARGETS csph3d_exe)
endif()
install(TARGETS ${CSPH_INSTALL_TARGETS}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/csph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csph/cases)
install(PROGRAMS scripts/csph_error scripts/csph_ref.py scripts/sedov.py DESTINATION ${CMAKE_INSTALL_DATADIR}/csph/scripts)

option(CSPH_TESTS "Build the Catch2 tests" ON)
if(CSPH_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
