cmake_minimum_required(VERSION 3.20)
project(twodof VERSION 0.1.0 LANGUAGES C CXX)

# twodof: a C++ toolkit for two-degree-of-freedom control.
# Layout (see docs/architecture.md): include/twodof/<layer>/, src/<layer>/, tests/<layer>/.
# Sources are collected per layer with CONFIGURE_DEPENDS globs so that adding a file to a
# layer needs no edit here.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TWODOF_BUILD_TESTS "Build the tests" ON)
option(TWODOF_BUILD_BENCH "Build the benchmarks" ON)
option(TWODOF_BUILD_TARGET_TESTS "Build the Cortex-M images and their QEMU tests (tests/target; needs gcc-arm-none-eabi and qemu-system-arm)" ON)
# Extra compile options for the test sources only, e.g. -O0 in the sanitized build
# (scripts/build.sh --sanitize): the code under test keeps the build type's optimization, and
# the test sources (GoogleTest bodies, little arithmetic) compile 2-5 times faster under the
# sanitizers at -O0.  The tests that compute their own references (extended precision, long
# simulations) keep the build type's flags: at -O0 they ran 5-8 times longer under the
# sanitizers (HighOrderAccuracy.* 5-8 s -> 36-45 s each), more than their compile saves.
set(TWODOF_TEST_COMPILE_OPTIONS "" CACHE STRING "Compile options added to the test sources only")
set(TWODOF_TESTS_KEEP_BUILD_FLAGS
  tests/analysis/test_high_order_accuracy.cpp tests/analysis/test_norms.cpp
  tests/lti/test_zoh_simulation.cpp tests/runtime/test_rst_fast_sampling.cpp)
list(TRANSFORM TWODOF_TESTS_KEEP_BUILD_FLAGS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
option(TWODOF_BUILD_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; scripts/fuzz.sh)" OFF)
# Sanitizers for everything built here, e.g. -DTWODOF_SANITIZE=address,undefined (scripts/fuzz.sh):
# any error report ends the program.
set(TWODOF_SANITIZE "" CACHE STRING "-fsanitize= list for every target (empty: none)")
if(TWODOF_SANITIZE)
  add_compile_options(-fsanitize=${TWODOF_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${TWODOF_SANITIZE})
endif()
if(TWODOF_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library
endif()

# ccache, when present, shares compiled objects between build trees (several build folders of
# one checkout compile identical sources).
find_program(TWODOF_CCACHE ccache)
if(TWODOF_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${TWODOF_CCACHE})
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
# cminpack (Debian libcminpack-dev): MINPACK's Levenberg-Marquardt for the ident layer.
find_path(TWODOF_CMINPACK_INCLUDE cminpack.h PATH_SUFFIXES cminpack-1 REQUIRED)
find_library(TWODOF_CMINPACK_LIB NAMES cminpack REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the output folder's manifest
# NLopt (optimization, design layer).  Debian ships two CMake packages named NLopt (the C
# library and the C++-algorithm build); either provides the API of nlopt.hpp.
find_package(NLopt CONFIG REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(TWODOF_NLOPT NLopt::nlopt_cxx)
else()
  set(TWODOF_NLOPT NLopt::nlopt)
endif()

# ---- runtime: header-only, C++17, no heap / exceptions / RTTI, depends on nothing -------
add_library(twodof_runtime INTERFACE)
add_library(twodof::runtime ALIAS twodof_runtime)
target_include_directories(twodof_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(twodof_runtime INTERFACE cxx_std_17)

# ---- the library: one static library per layer, so that a layer builds and tests alone ------
# Dependencies point down only (docs/architecture.md):
#   lti <- analysis <- control <- design <- ident;  control + runtime <- sim <- report;
#   ident <- report;  control <- codegen
set(TWODOF_LAYER_DEPS_lti)
set(TWODOF_LAYER_DEPS_analysis lti)
set(TWODOF_LAYER_DEPS_control analysis)
set(TWODOF_LAYER_DEPS_design control)
set(TWODOF_LAYER_DEPS_ident design)
set(TWODOF_LAYER_DEPS_sim control design)
set(TWODOF_LAYER_DEPS_report sim design ident)
set(TWODOF_LAYER_DEPS_codegen control)
set(TWODOF_LAYERS lti analysis control design ident sim report codegen)
set(TWODOF_LAYER_TARGETS)
foreach(layer IN LISTS TWODOF_LAYERS)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  if(NOT _src)
    # A layer with no sources yet is a header-only interface.
    add_library(twodof_${layer} INTERFACE)
    set(_scope INTERFACE)
  else()
    add_library(twodof_${layer} STATIC ${_src})
    set(_scope PUBLIC)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(twodof_${layer} PRIVATE -Wall -Wextra -Wpedantic)
    endif()
    # pkg-config links the static layers, dependents first (layers are listed bottom-up).
    list(PREPEND TWODOF_PC_LIBS "-ltwodof_${layer}")
  endif()
  add_library(twodof::${layer} ALIAS twodof_${layer})
  target_include_directories(twodof_${layer} ${_scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(twodof_${layer} ${_scope} cxx_std_20)
  target_link_libraries(twodof_${layer} ${_scope} Eigen3::Eigen twodof_runtime Threads::Threads)
  foreach(dep IN LISTS TWODOF_LAYER_DEPS_${layer})
    target_link_libraries(twodof_${layer} ${_scope} twodof_${dep})
  endforeach()
  if(TWODOF_SANITIZE)  # a sanitized library needs the sanitizers' runtime where it is linked
    target_link_options(twodof_${layer} INTERFACE -fsanitize=${TWODOF_SANITIZE})
  endif()
  list(APPEND TWODOF_LAYER_TARGETS twodof_${layer})
endforeach()
target_include_directories(twodof_ident PRIVATE ${TWODOF_CMINPACK_INCLUDE})
target_link_libraries(twodof_ident PRIVATE ${TWODOF_CMINPACK_LIB})
target_link_libraries(twodof_report PRIVATE OpenSSL::Crypto)  # report/output_folder.hpp
target_link_libraries(twodof_design PRIVATE ${TWODOF_NLOPT})
# Only report/ writes JSON (its results.hpp includes nlohmann/json.hpp): the other layers, and
# a downstream project that uses only them, need no nlohmann_json (find_package components).
target_link_libraries(twodof_report PUBLIC nlohmann_json::nlohmann_json)
# Everything at once: target_link_libraries(app twodof::twodof)
add_library(twodof INTERFACE)
add_library(twodof::twodof ALIAS twodof)
target_link_libraries(twodof INTERFACE ${TWODOF_LAYER_TARGETS})

# ---- serve: the `twodof tune` server, above report and below cli -----------------------------
# An application layer like cli, so not part of the installed library.  cpp-httplib is Debian's
# split build (declarations in httplib.h, the code in libcpp-httplib.so): its pkg-config flags
# must match the library's.  The page (web/) is compiled in by cmake/embed_web.cmake.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TWODOF_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
set(TWODOF_WEB_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp)
add_custom_command(OUTPUT ${TWODOF_WEB_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${TWODOF_WEB_ASSETS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
  DEPENDS web/tune.html web/tune.css web/tune.js cmake/embed_web.cmake
  COMMENT "Embedding web/ (the tune page)")
file(GLOB TWODOF_SERVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/serve/*.cpp)
add_library(twodof_serve STATIC ${TWODOF_SERVE_SOURCES} ${TWODOF_WEB_ASSETS})
target_link_libraries(twodof_serve PUBLIC twodof_report nlohmann_json::nlohmann_json
                                   PRIVATE PkgConfig::TWODOF_HTTPLIB)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(twodof_serve PRIVATE -Wall -Wextra -Wpedantic)
endif()

# ---- the command line ---------------------------------------------------------------------
file(GLOB TWODOF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp
                                               ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/methods/*.cpp)
# An OBJECT library: every object (and so every static method registration in
# src/cli/methods/) reaches the executable and the tests that link it.
add_library(twodof_cli_lib OBJECT ${TWODOF_CLI_SOURCES})
target_include_directories(twodof_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(twodof_cli_lib PUBLIC twodof twodof_serve nlohmann_json::nlohmann_json
                                     tomlplusplus::tomlplusplus CLI11::CLI11)
add_executable(twodof_cli ${CMAKE_CURRENT_SOURCE_DIR}/src/cli_main/main.cpp)
set_target_properties(twodof_cli PROPERTIES OUTPUT_NAME twodof)
target_link_libraries(twodof_cli PRIVATE twodof_cli_lib)

# ---- install: find_package(twodof) and pkg-config ----------------------------------------
# One export set per component (cmake/twodofConfig.cmake.in loads those asked for and their
# dependencies: find_package(twodof COMPONENTS analysis) needs neither nlohmann_json nor the
# upper layers); twodof::twodof, over all of them, comes with the full package.
include(CMakePackageConfigHelpers)
foreach(component runtime ${TWODOF_LAYERS})
  # installed as twodof::<layer>, the names of the build tree's aliases
  set_target_properties(twodof_${component} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS twodof_${component} EXPORT twodof_${component}_targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT twodof_${component}_targets NAMESPACE twodof::
          FILE twodof-${component}-targets.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twodof)
endforeach()
install(TARGETS twodof EXPORT twodof_all_targets)
install(EXPORT twodof_all_targets NAMESPACE twodof:: FILE twodof-targets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twodof)
install(TARGETS twodof_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/twodof DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
configure_package_config_file(cmake/twodofConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/twodofConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twodof)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/twodofConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/twodofConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/twodofConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twodof)
if(TWODOF_SANITIZE)
  list(APPEND TWODOF_PC_LIBS "-fsanitize=${TWODOF_SANITIZE}")
endif()
string(JOIN " " TWODOF_PC_LIBS ${TWODOF_PC_LIBS})
# Relocatable: the prefix is found from the .pc file's own place, so that
# `cmake --install --prefix DIR` yields a working file for any DIR.
file(RELATIVE_PATH TWODOF_PC_PREFIX_REL "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" TWODOF_PC_PREFIX_REL "${TWODOF_PC_PREFIX_REL}")
configure_file(cmake/twodof.pc.in ${CMAKE_CURRENT_BINARY_DIR}/twodof.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/twodof.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- tests: one GoogleTest executable per folder under tests/ ----------------------------
if(TWODOF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(TWODOF_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  # Which libraries each test folder links (a folder tests its layer and what is below it).
  set(TWODOF_TEST_LIBS_lti twodof_lti)
  set(TWODOF_TEST_LIBS_analysis twodof_analysis)
  set(TWODOF_TEST_LIBS_control twodof_control)
  set(TWODOF_TEST_LIBS_runtime twodof_runtime twodof_control twodof_design)
  set(TWODOF_TEST_LIBS_codegen twodof_codegen twodof_cli_lib)
  set(TWODOF_TEST_LIBS_design twodof_design)
  set(TWODOF_TEST_LIBS_ident twodof_ident)
  set(TWODOF_TEST_LIBS_sim twodof_sim twodof_report)
  set(TWODOF_TEST_LIBS_papers twodof twodof_cli_lib)
  set(TWODOF_TEST_LIBS_cli twodof twodof_cli_lib)
  set(TWODOF_TEST_LIBS_install twodof)
  set(TWODOF_TEST_LIBS_serve twodof_serve twodof_cli_lib PkgConfig::TWODOF_HTTPLIB)
  foreach(folder lti analysis control runtime codegen design ident sim papers cli install serve)
    file(GLOB _tsrc CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/*.cpp)
    if(_tsrc)
      add_executable(test_${folder} ${_tsrc})
      target_link_libraries(test_${folder} PRIVATE ${TWODOF_TEST_LIBS_${folder}} GTest::gtest_main)
      target_include_directories(test_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
      if(TWODOF_TEST_COMPILE_OPTIONS)
        set(_tfast ${_tsrc})
        list(REMOVE_ITEM _tfast ${TWODOF_TESTS_KEEP_BUILD_FLAGS})
        set_property(SOURCE ${_tfast} APPEND PROPERTY COMPILE_OPTIONS ${TWODOF_TEST_COMPILE_OPTIONS})
      endif()
      target_compile_definitions(test_${folder} PRIVATE
        TWODOF_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        TWODOF_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
        TWODOF_CLI="$<TARGET_FILE:twodof_cli>"
        TWODOF_C_COMPILER="${CMAKE_C_COMPILER}"
        TWODOF_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
        TWODOF_CMAKE_COMMAND="${CMAKE_COMMAND}")
      if(folder MATCHES "^(codegen|papers|cli|sim|install|serve)$")
        add_dependencies(test_${folder} twodof_cli)
      endif()
      gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
    endif()
  endforeach()
  # ---- analysis: SLICOT cross-checks of hinfnorm (AB13DD) and lyap (SB03MD), optional ----
  # The tests skip themselves (GTEST_SKIP) when libslicot is absent.
  if(TARGET test_analysis)
    find_library(TWODOF_SLICOT_LIB NAMES slicot)
    if(TWODOF_SLICOT_LIB)
      find_library(TWODOF_LAPACK_LIB NAMES lapack)
      find_library(TWODOF_BLAS_LIB NAMES blas)
      find_library(TWODOF_GFORTRAN_LIB NAMES gfortran libgfortran.so.5)
      target_link_libraries(test_analysis PRIVATE ${TWODOF_SLICOT_LIB})
      foreach(_lib TWODOF_LAPACK_LIB TWODOF_BLAS_LIB TWODOF_GFORTRAN_LIB)
        if(${_lib})
          target_link_libraries(test_analysis PRIVATE ${${_lib}})
        endif()
      endforeach()
      target_compile_definitions(test_analysis PRIVATE TWODOF_HAVE_SLICOT=1)
    endif()
  endif()
  # Extra per-folder CMake (e.g. the C++17 -fno-exceptions compile check of runtime/).
  foreach(folder runtime install codegen target serve)
    if(folder STREQUAL "target" AND NOT TWODOF_BUILD_TARGET_TESTS)
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/CMakeLists.txt)
      add_subdirectory(tests/${folder})
    endif()
  endforeach()
endif()

if(TWODOF_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TWODOF_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB _bsrc CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
    foreach(b IN LISTS _bsrc)
      get_filename_component(_n ${b} NAME_WE)
      add_executable(${_n} ${b})
      target_link_libraries(${_n} PRIVATE twodof benchmark::benchmark)
      target_include_directories(${_n} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
    endforeach()
  endif()
endif()
