# The relative layout shared by the build tree and the install, so that the
# executables find what they need from their own location, with no path of
# the build machine compiled in.
#
# Data (src/data_paths.h): IFD_DATA_FROM_BIN is the path from the installed
# bin directory to the installed data (../share/ifd with the default
# GNUInstallDirs). The build tree repeats it: executables in build/bin and
# the data at build/bin/${IFD_DATA_FROM_BIN} (build/share/ifd), a symbolic
# link to data/ (a copy where links cannot be made; then re-run CMake after
# editing data/).
#
# Shared libraries (BUILD_SHARED_LIBS): the installed executables find them
# through an RPATH relative to their own location.
include(GNUInstallDirs)

set(IFD_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ifd)
file(RELATIVE_PATH IFD_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_DATADIR}/ifd)

get_filename_component(IFD_BUILD_DATADIR
  ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${IFD_DATA_FROM_BIN} ABSOLUTE)
get_filename_component(ifd_build_data_parent ${IFD_BUILD_DATADIR} DIRECTORY)
file(MAKE_DIRECTORY ${ifd_build_data_parent})
if(IS_DIRECTORY ${IFD_BUILD_DATADIR} AND NOT IS_SYMLINK ${IFD_BUILD_DATADIR})
  file(REMOVE_RECURSE ${IFD_BUILD_DATADIR})  # an earlier copy
endif()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${IFD_BUILD_DATADIR}
  SYMBOLIC COPY_ON_ERROR)

if(BUILD_SHARED_LIBS AND NOT DEFINED CMAKE_INSTALL_RPATH)
  file(RELATIVE_PATH ifd_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
    ${CMAKE_INSTALL_FULL_LIBDIR})
  set(CMAKE_INSTALL_RPATH "$ORIGIN/${ifd_lib_from_bin}")
endif()
