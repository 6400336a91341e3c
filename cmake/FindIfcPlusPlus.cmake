# Finds IfcPlusPlus (Debian libifcplusplus-dev: headers in /usr/include/ifcpp, the library in
# /usr/lib/ifcplusplus, no CMake or pkg-config files) and the Boost headers its headers include.
# Defines IfcPlusPlus::IfcPlusPlus.
find_path(IfcPlusPlus_INCLUDE_DIR ifcpp/model/BuildingModel.h)
find_library(IfcPlusPlus_LIBRARY NAMES IfcPlusPlus
  PATHS /usr/lib/ifcplusplus /usr/local/lib/ifcplusplus
  PATH_SUFFIXES ifcplusplus)
find_package(Boost 1.65 QUIET)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(IfcPlusPlus
  REQUIRED_VARS IfcPlusPlus_LIBRARY IfcPlusPlus_INCLUDE_DIR Boost_INCLUDE_DIRS
  REASON_FAILURE_MESSAGE "install the Debian packages libifcplusplus-dev and libboost-dev (./dev deps does)")
if(IfcPlusPlus_FOUND AND NOT TARGET IfcPlusPlus::IfcPlusPlus)
  add_library(IfcPlusPlus::IfcPlusPlus SHARED IMPORTED)
  set_target_properties(IfcPlusPlus::IfcPlusPlus PROPERTIES
    IMPORTED_LOCATION "${IfcPlusPlus_LIBRARY}"
    IMPORTED_NO_SONAME FALSE
    INTERFACE_INCLUDE_DIRECTORIES "${IfcPlusPlus_INCLUDE_DIR};${Boost_INCLUDE_DIRS}")
endif()
mark_as_advanced(IfcPlusPlus_INCLUDE_DIR IfcPlusPlus_LIBRARY)
