# mkt_lninclude(<dest> <srcdir>)
#
# This file is part of mkt (GPL-3.0-or-later: see LICENSE at the repository root).
#
# Make <dest> a flat folder of symbolic links to every source file below <srcdir>,
# like OpenFOAM's wmakeLnInclude (same file patterns, same pruned folders). Runs at
# configure time; re-running only adds links that are missing and drops dead ones,
# so it costs ~1 s for the folders the plug-in needs.
function(mkt_lninclude dest srcdir)
  if(NOT IS_DIRECTORY "${srcdir}")
    message(FATAL_ERROR "mkt_lninclude: ${srcdir} is not a folder")
  endif()
  file(MAKE_DIRECTORY "${dest}")
  file(GLOB_RECURSE _files LIST_DIRECTORIES false FOLLOW_SYMLINKS
       "${srcdir}/*.[CHch]" "${srcdir}/*.cc" "${srcdir}/*.hh" "${srcdir}/*.[ch]xx"
       "${srcdir}/*.[ch]pp" "${srcdir}/*.type")
  foreach(_f ${_files})
    file(RELATIVE_PATH _rel "${srcdir}" "${_f}")
    # wmakeLnInclude prunes lnInclude, Make, config and noLink folders
    if(_rel MATCHES "(^|/)(lnInclude|Make|config|noLink)/")
      continue()
    endif()
    get_filename_component(_name "${_f}" NAME)
    if(DEFINED _seen_${_name})
      message(WARNING "mkt_lninclude: ${_name} appears twice below ${srcdir}; keeping the first")
      continue()
    endif()
    set(_seen_${_name} 1)
    set(_link "${dest}/${_name}")
    if(IS_SYMLINK "${_link}")
      file(READ_SYMLINK "${_link}" _target)
      if(_target STREQUAL "${_f}")
        continue()
      endif()
      file(REMOVE "${_link}")
    endif()
    file(CREATE_LINK "${_f}" "${_link}" SYMBOLIC)
  endforeach()
  # drop links whose target has gone (a renamed source file)
  file(GLOB _links LIST_DIRECTORIES false "${dest}/*")
  foreach(_l ${_links})
    if(IS_SYMLINK "${_l}" AND NOT EXISTS "${_l}")
      file(REMOVE "${_l}")
    endif()
  endforeach()
endfunction()
