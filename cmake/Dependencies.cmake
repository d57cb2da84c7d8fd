# Third-party packages, all from Debian 12 (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 2 REQUIRED)  # the command line (app/ only)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(assimp 5 REQUIRED)  # mesh objects (sim/mesh)
find_package(Qhull REQUIRED)     # their convex pieces (libqhull_r)

find_package(mujoco 2.2 REQUIRED)
# Debian's mujoco target lists /usr/include/libqhull_r/, which only libqhull-dev provides.
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mj_inc_ok)
foreach(_dir IN LISTS _mj_inc)
  if(EXISTS "${_dir}")
    list(APPEND _mj_inc_ok "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc_ok}")

# libtorch (Debian's libtorch-dev): only the trainer (app/train) and its test link it. Found here, at the
# top, because its imported targets are visible only below the directory that finds them.
# The real-robot backend, only where libfranka is installed (it is not a Debian package: README
# "On a real Panda" builds it from source; pass -DCMAKE_PREFIX_PATH=/opt/libfranka or wherever it went).
find_package(Franka 0.9 QUIET)
if(Franka_FOUND)
  message(STATUS "libfranka ${Franka_VERSION}: building the libfranka backend")
else()
  message(STATUS "libfranka not found: `handover robot` has the mock backend only")
endif()
find_package(Torch QUIET)
