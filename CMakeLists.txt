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
add_library(csph ${CSPH_SOURCES})
target_include_directories(csph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(csph PUBLIC PkgConfig::PETSC PkgConfig::HDF5 MPI::MPI_C ${METIS_LIBRARY} m)
target_compile_options(csph PRIVATE -Wall -Wextra)

add_executable(csph_exe src/main.c)
set_target_properties(csph_exe PROPERTIES OUTPUT_NAME csph)
target_link_libraries(csph_exe PRIVATE csph)
target_compile_options(csph_exe PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS csph csph_exe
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
