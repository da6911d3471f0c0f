# SPDX-License-Identifier: GPL-2.0-or-later
# The build habits of every target of the project, in one place: warnings, -Werror for CI, sanitizers, ccache.
# Included by the top-level CMakeLists.txt after its find_package calls and before the rooms are added, so the
# settings are directory-wide and reach every library, test, benchmark and fuzz harness (rooms added later inherit
# them with nothing to write). Third-party headers come in as SYSTEM include folders (imported targets are, and
# the rooms add ViSP's, PCL's and Simbody's folders with SYSTEM), so their warnings stay theirs.

option(P2PVS_WERROR "Turn every compiler warning into an error (CI turns it on)" OFF)
set(P2PVS_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")
set_property(CACHE P2PVS_SANITIZE PROPERTY STRINGS "" "address,undefined" "thread")
option(P2PVS_LIBFUZZER "Link the fuzz harnesses of test/fuzz with libFuzzer (clang only)" OFF)
option(P2PVS_CCACHE "Launch the compilers through ccache when it is installed" ON)

# The warnings, also handed to the outside project of test/package so the README's snippet is held to them.
set(P2PVS_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow)
if(P2PVS_WERROR)
  list(APPEND P2PVS_WARNING_FLAGS -Werror)
endif()
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${P2PVS_WARNING_FLAGS}>")

if(P2PVS_SANITIZE)
  if(P2PVS_SANITIZE STREQUAL "address,undefined" OR P2PVS_SANITIZE STREQUAL "undefined,address")
    # -fno-sanitize-recover: a UBSan finding aborts the process, so the test that triggers it fails. nonnull-attribute
    # stays recoverable so that test/sanitizers/ubsan.supp can suppress it in ViSP's vpArray2D.h (the reason is
    # there); halt_on_error=1 (scripts/sanitize.sh) still stops on any finding it does not name.
    set(p2pvs_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize-recover=nonnull-attribute)
  elseif(P2PVS_SANITIZE STREQUAL "address" OR P2PVS_SANITIZE STREQUAL "undefined" OR P2PVS_SANITIZE STREQUAL "thread")
    set(p2pvs_sanitize_flags -fsanitize=${P2PVS_SANITIZE})
    if(P2PVS_SANITIZE STREQUAL "undefined")
      list(APPEND p2pvs_sanitize_flags -fno-sanitize-recover=all)
    endif()
  else()
    message(FATAL_ERROR "P2PVS_SANITIZE='${P2PVS_SANITIZE}': expected 'address,undefined' or 'thread' "
                        "(ThreadSanitizer cannot be combined with AddressSanitizer)")
  endif()
  # Frame pointers give the sanitizers' fast unwinder whole stacks in the reports.
  list(APPEND p2pvs_sanitize_flags -fno-omit-frame-pointer)
  add_compile_options(${p2pvs_sanitize_flags})
  add_link_options(${p2pvs_sanitize_flags})
  message(STATUS "p2pvs: built with ${p2pvs_sanitize_flags}")
endif()

if(P2PVS_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "P2PVS_LIBFUZZER needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage feedback from the project's own code (the system's yaml-cpp and libpng are not instrumented); only
  # the harnesses link libFuzzer itself (test/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Debian 12's PCL is built as C++14, where Eigen gives its classes (pcl::PointCloud among them) their own operator
# new, on malloc; in a C++17 build Eigen drops it for the language's aligned new. A PCL template instantiated in our
# C++17 code (the shared_ptr deleter of a pcl::PointCloud, for one) then interposes PCL's own and frees with operator
# delete what PCL allocated with malloc: AddressSanitizer's alloc-dealloc-mismatch in pcl::io::vtk2mesh, as soon as a
# binary also links the detector. Every target is built with PCL's ABI instead; p2pvs_vision hands the definition to
# the installed package's users (src/vision/CMakeLists.txt), and test_pcl_abi checks it holds.
set(P2PVS_PCL_ABI_DEFINITIONS EIGEN_HAS_CXX17_OVERALIGN=0)
add_compile_definitions(${P2PVS_PCL_ABI_DEFINITIONS})

# ccache, when installed and no launcher was chosen: scripts/build.sh sets CCACHE_BASEDIR so that clones in other
# folders share the cache entries.
if(P2PVS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(P2PVS_CCACHE_PROGRAM ccache)
  if(P2PVS_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${P2PVS_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${P2PVS_CCACHE_PROGRAM})
  endif()
endif()
