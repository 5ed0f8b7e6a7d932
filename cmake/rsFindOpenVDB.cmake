# OpenVDB (Debian 12: libopenvdb-dev 10), as the target OpenVDB::openvdb.
# Debian ships FindOpenVDB.cmake (not a package config) in its own folder.
# (Its Imath config warns about a missing PyImath library; that is harmless.)
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB"
  "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
if (NOT TARGET OpenVDB::openvdb)
  message(FATAL_ERROR "FindOpenVDB did not define OpenVDB::openvdb (scripts/install-deps.sh installs libopenvdb-dev)")
endif ()
