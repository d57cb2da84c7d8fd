cmake_minimum_required(VERSION 3.22)
project(handover_sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HANDOVER_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(HANDOVER_WERROR "Treat warnings as errors" ON)

# Sanitizer build type: ASan + UBSan, optimised enough to keep the physics tests quick.
# GCC documents that sanitizers can cause false -Wmaybe-uninitialized warnings (seen in libstdc++'s regex).
set(CMAKE_CXX_FLAGS_ASAN "-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -Wno-maybe-uninitialized")
set(CMAKE_C_FLAGS_ASAN "${CMAKE_CXX_FLAGS_ASAN}")
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")

add_compile_options(-Wall -Wextra)
if(HANDOVER_WERROR)
  add_compile_options(-Werror)
endif()
if(HANDOVER_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 warns inside its own avx512fintrin.h when Eigen uses AVX-512 (GCC bug 105593, a false positive).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/Dependencies.cmake)

# Scene data is read from the source tree unless HANDOVER_SCENES_DIR says otherwise at run time.
set(HANDOVER_DEFAULT_SCENES_DIR "${CMAKE_SOURCE_DIR}/scenes")

add_subdirectory(perception)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(benchmarks)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
