cmake_minimum_required(VERSION 3.20)
project(mpsflow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MPSFLOW_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(MPSFLOW_TESTS "Build the test suite" ON)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# Floating-point operations are assumed not to trap, which lets GCC vectorise selects such as
# the kernels' `r < r_e ? w : 0` (mps/kernel.hpp). Values are unchanged; only a run with
# floating-point traps enabled (PETSc's -fp_trap) could see an operation the branch avoided.
add_compile_options(-fno-trapping-math)
if(MPSFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Git commit for provenance: regenerated at every build (not only at configure time), so a
# binary reports the commit it was built from (cmake/commit_id.cmake).
set(MPSFLOW_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/commit_id.cpp)
add_custom_target(mpsflow_commit_id ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${MPSFLOW_COMMIT_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/cmake/commit_id.cmake
  BYPRODUCTS ${MPSFLOW_COMMIT_SOURCE}
  COMMENT "Recording the git commit for provenance")

# One static library per module (src/<module>/*.cpp); dependencies point downward.
function(mpsflow_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(mpsflow_${name} STATIC ${srcs})
    target_include_directories(mpsflow_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
    target_link_libraries(mpsflow_${name} PUBLIC ${M_DEPS})
  else()  # header-only (or not yet written) module
    add_library(mpsflow_${name} INTERFACE)
    target_include_directories(mpsflow_${name} INTERFACE ${CMAKE_SOURCE_DIR}/include)
    target_link_libraries(mpsflow_${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

mpsflow_module(core DEPS MPI::MPI_CXX)
target_compile_definitions(mpsflow_core PRIVATE MPSFLOW_VERSION="${PROJECT_VERSION}")
target_sources(mpsflow_core PRIVATE ${MPSFLOW_COMMIT_SOURCE})
add_dependencies(mpsflow_core mpsflow_commit_id)
mpsflow_module(particles DEPS mpsflow_core)
mpsflow_module(geometry DEPS mpsflow_particles)
mpsflow_module(neighbor DEPS mpsflow_particles)
mpsflow_module(mps DEPS mpsflow_neighbor)
mpsflow_module(parallel DEPS mpsflow_neighbor ${METIS_LIBRARY})
target_include_directories(mpsflow_core PUBLIC ${METIS_INCLUDE_DIR})
mpsflow_module(bc DEPS mpsflow_mps mpsflow_geometry mpsflow_parallel)
mpsflow_module(ppe DEPS mpsflow_mps mpsflow_parallel PkgConfig::PETSC)
mpsflow_module(io DEPS mpsflow_geometry mpsflow_mps PkgConfig::YAMLCPP)
mpsflow_module(output DEPS mpsflow_particles PkgConfig::HDF5MPI)
mpsflow_module(diag DEPS mpsflow_mps mpsflow_parallel mpsflow_geometry nlohmann_json::nlohmann_json)
mpsflow_module(time DEPS mpsflow_bc mpsflow_ppe mpsflow_diag mpsflow_io mpsflow_output)
mpsflow_module(driver DEPS mpsflow_time mpsflow_io mpsflow_diag mpsflow_output
               nlohmann_json::nlohmann_json)

add_library(mpsflow INTERFACE)
target_link_libraries(mpsflow INTERFACE mpsflow_driver)

add_executable(mpsflow_exe src/app/main.cpp)
set_target_properties(mpsflow_exe PROPERTIES OUTPUT_NAME mpsflow)
target_link_libraries(mpsflow_exe PRIVATE mpsflow)
install(TARGETS mpsflow_exe RUNTIME DESTINATION bin)

if(MPSFLOW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
