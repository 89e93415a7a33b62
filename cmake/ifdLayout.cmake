# The relative layout shared by the build tree and the install, so that the
# executables find what they need from their own location, with no path of
# the build machine compiled in.
#
# Data (src/io/data_paths.h): IFD_DATA_FROM_BIN is the path from the installed
# bin directory to the installed data (../share/ifd with the default
# GNUInstallDirs). The build tree repeats it: executables in build/bin and
# the data at build/bin/${IFD_DATA_FROM_BIN} (build/share/ifd), a symbolic
# link to data/ (a copy where links cannot be made; then re-run CMake after
# editing data/).
#
# Headers: the build includes every header by the path it is installed
# under, "ifd/<layer>/<file>.h" (cmake/ifdInstall.cmake). The build's include
# tree, build/include/ifd/, holds a symbolic link per layer folder of src/
# (ifd/core -> src/core, ...) and one to residuals/ and to maneuvers/.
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

set(IFD_BUILD_INCLUDEDIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${IFD_BUILD_INCLUDEDIR}/ifd)
file(GLOB ifd_src_entries LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/src/*)
set(ifd_header_folders ${PROJECT_SOURCE_DIR}/residuals
  ${PROJECT_SOURCE_DIR}/maneuvers)
foreach(entry IN LISTS ifd_src_entries)
  if(IS_DIRECTORY ${entry})
    list(APPEND ifd_header_folders ${entry})
  endif()
endforeach()
foreach(folder IN LISTS ifd_header_folders)
  get_filename_component(name ${folder} NAME)
  set(link ${IFD_BUILD_INCLUDEDIR}/ifd/${name})
  if(NOT IS_SYMLINK ${link})
    file(CREATE_LINK ${folder} ${link} SYMBOLIC RESULT failed)
    if(failed)
      message(FATAL_ERROR "cannot link ${link} to ${folder}: ${failed}")
    endif()
  endif()
endforeach()
