# MuJoCo 2.2.2 as Debian packages it: its imported target names /usr/include/libqhull_r/, which only
# libqhull-dev creates and which MuJoCo's public headers never include. Keep the paths that exist.
find_package(mujoco REQUIRED)
get_target_property(_tensegrone_mj_dirs mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_tensegrone_mj_keep "")
foreach(_dir IN LISTS _tensegrone_mj_dirs)
  if(EXISTS "${_dir}")
    list(APPEND _tensegrone_mj_keep "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_tensegrone_mj_keep}")
