# Independent-engine comparison of spindle's dynamics against MuJoCo (libmujoco-dev).
find_package(mujoco REQUIRED)

# Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
# mujoco::mujoco without depending on the package that provides it; CMake refuses non-existent
# include paths of imported targets, and the MuJoCo API headers do not need qhull. Drop such paths.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes "")
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_existing_includes "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing_includes}")

spindle_test(test_mujoco_compare test_mujoco_compare.cpp)
# TinyXML (already found by the top-level CMakeLists for the URDF loader) writes the repaired URDF
# copies that both engines load.
target_link_libraries(test_mujoco_compare PRIVATE mujoco::mujoco PkgConfig::TINYXML)
