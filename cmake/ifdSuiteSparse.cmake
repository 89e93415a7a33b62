# SuiteSparse's KLU and UMFPACK (src/solvers/newton_lu.cc) as the imported targets
# SuiteSparse::KLU and SuiteSparse::UMFPACK. Included by the build and by the
# installed ifdConfig.cmake: ifd_core links them PRIVATE, which a static
# libifd_core.a passes on to whatever links it ($<LINK_ONLY:...> in the
# exported targets), so a consumer must find them too.
#
# A shared library (Debian's libklu.so, the one find_library prefers) brings
# its own dependencies. A static one, chosen with e.g.
# -DIFD_KLU_LIBRARY=/usr/lib/x86_64-linux-gnu/libklu.a, gets the libraries it
# needs (SuiteSparse's, BLAS, LAPACK, METIS; recursively where those are
# static too) as its link interface, found the same way.
#
# Sets IFD_SUITESPARSE_FOUND, and IFD_SUITESPARSE_MESSAGE when it is false.
include_guard(GLOBAL)

# The direct dependencies of each library (its ELF NEEDED entries on Debian
# 12); m and gomp come with the toolchain.
set(ifd_suitesparse_deps_klu amd colamd btf suitesparseconfig)
set(ifd_suitesparse_deps_umfpack cholmod amd suitesparseconfig blas)
set(ifd_suitesparse_deps_cholmod amd colamd ccolamd camd suitesparseconfig
  metis lapack blas gomp)
set(ifd_suitesparse_deps_amd suitesparseconfig)
set(ifd_suitesparse_deps_camd suitesparseconfig)
set(ifd_suitesparse_deps_colamd suitesparseconfig)
set(ifd_suitesparse_deps_ccolamd suitesparseconfig)
set(ifd_suitesparse_deps_suitesparseconfig m)
set(ifd_suitesparse_deps_lapack blas)

# ifd_suitesparse_link_interface(<out> <name>): what must be linked after the
# library <name> found at IFD_<NAME>_LIBRARY: nothing if it is shared, its
# dependencies if it is static. Missing ones go to the global property
# IFD_SUITESPARSE_MISSING.
function(ifd_suitesparse_link_interface out name)
  string(TOUPPER ${name} upper)
  set(interface "")
  if(IFD_${upper}_LIBRARY MATCHES "${CMAKE_STATIC_LIBRARY_SUFFIX}$")
    foreach(dep IN LISTS ifd_suitesparse_deps_${name})
      if(dep STREQUAL "m" OR dep STREQUAL "gomp")
        list(APPEND interface ${dep})
        continue()
      endif()
      string(TOUPPER ${dep} dep_upper)
      find_library(IFD_${dep_upper}_LIBRARY NAMES ${dep})
      if(NOT IFD_${dep_upper}_LIBRARY)
        set_property(GLOBAL APPEND PROPERTY IFD_SUITESPARSE_MISSING
          "lib${dep} (needed by the static ${IFD_${upper}_LIBRARY})")
        continue()
      endif()
      ifd_suitesparse_link_interface(dep_interface ${dep})
      list(APPEND interface ${IFD_${dep_upper}_LIBRARY} ${dep_interface})
    endforeach()
  endif()
  set(${out} ${interface} PARENT_SCOPE)
endfunction()

find_path(IFD_SUITESPARSE_INCLUDE_DIR suitesparse/klu.h)
if(NOT IFD_SUITESPARSE_INCLUDE_DIR)
  set_property(GLOBAL APPEND PROPERTY IFD_SUITESPARSE_MISSING
    "suitesparse/klu.h (set IFD_SUITESPARSE_INCLUDE_DIR)")
endif()
foreach(ifd_name IN ITEMS klu umfpack)
  string(TOUPPER ${ifd_name} ifd_upper)
  find_library(IFD_${ifd_upper}_LIBRARY NAMES ${ifd_name})
  if(NOT IFD_${ifd_upper}_LIBRARY)
    set_property(GLOBAL APPEND PROPERTY IFD_SUITESPARSE_MISSING
      "lib${ifd_name} (set IFD_${ifd_upper}_LIBRARY)")
    continue()
  endif()
  ifd_suitesparse_link_interface(ifd_interface ${ifd_name})
  set(ifd_interface_${ifd_upper} ${ifd_interface})
endforeach()

get_property(ifd_missing GLOBAL PROPERTY IFD_SUITESPARSE_MISSING)
if(ifd_missing)
  set(IFD_SUITESPARSE_FOUND FALSE)
  list(JOIN ifd_missing ", " ifd_missing)
  string(CONCAT IFD_SUITESPARSE_MESSAGE "SuiteSparse KLU/UMFPACK: not "
    "found: ${ifd_missing} (Debian: libsuitesparse-dev)")
else()
  set(IFD_SUITESPARSE_FOUND TRUE)
  foreach(ifd_upper IN ITEMS KLU UMFPACK)
    if(NOT TARGET SuiteSparse::${ifd_upper})
      add_library(SuiteSparse::${ifd_upper} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${ifd_upper} PROPERTIES
        IMPORTED_LOCATION ${IFD_${ifd_upper}_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${IFD_SUITESPARSE_INCLUDE_DIR}
        INTERFACE_LINK_LIBRARIES "${ifd_interface_${ifd_upper}}")
    endif()
  endforeach()
endif()
