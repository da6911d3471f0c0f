# SPDX-License-Identifier: GPL-2.0-or-later
# Adds every sub-folder of the current folder that has a CMakeLists.txt: one per room, so rooms are added by
# creating their folder and nothing else has to change.
function(p2pvs_add_room_subdirectories)
  file(GLOB rooms LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(room ${rooms})
    if(IS_DIRECTORY ${room} AND EXISTS ${room}/CMakeLists.txt)
      add_subdirectory(${room})
    endif()
  endforeach()
endfunction()
