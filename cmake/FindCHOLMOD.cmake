# SPDX-License-Identifier: GPL-3.0-or-later
# Finds CHOLMOD (SuiteSparse; Debian: libsuitesparse-dev). SuiteSparse 5 ships neither a CMake
# package nor a pkg-config file, so the header and the library are looked for directly (its
# header in include/suitesparse/ on Debian, in include/ elsewhere).
# Sets CHOLMOD_FOUND, CHOLMOD_INCLUDE_DIR, CHOLMOD_LIBRARIES (full paths: cholmod and the
# SuiteSparse libraries it needs, so that an exported static libhqkit links without this file).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)
foreach(dep amd camd colamd ccolamd)
  string(TOUPPER ${dep} DEP)
  find_library(CHOLMOD_${DEP}_LIBRARY ${dep})
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR SUITESPARSE_CONFIG_LIBRARY)
if(CHOLMOD_FOUND)
  set(CHOLMOD_LIBRARIES ${CHOLMOD_LIBRARY})
  foreach(dep AMD CAMD COLAMD CCOLAMD)
    if(CHOLMOD_${dep}_LIBRARY)
      list(APPEND CHOLMOD_LIBRARIES ${CHOLMOD_${dep}_LIBRARY})
    endif()
  endforeach()
  list(APPEND CHOLMOD_LIBRARIES ${SUITESPARSE_CONFIG_LIBRARY})
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY)
