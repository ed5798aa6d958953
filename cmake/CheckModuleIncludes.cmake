# cmake -DROOT=<source tree> -P CheckModuleIncludes.cmake
# Holds DESIGN.md's one-way module graph: core ← image ← scene ← shading ← raster | ray ← render ← tools
# ← cli, raster and ray never including each other. Reads every #include of src/<module>/ and
# include/shadelab/<module>/ and fails, naming file and line, where a module includes a header of a
# module it may not use. A module may use its own headers, those of the modules in its row of DESIGN.md's
# table, and theirs in turn (render uses raster, raster uses shading: render may include shading).
# Both spellings are read: "shadelab/<module>/…" (public) and "<module>/…" (private, under src/).
cmake_minimum_required(VERSION 3.20)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P CheckModuleIncludes.cmake")
endif()

set(modules core image scene shading raster ray render tools cli)
# The "may use" column of DESIGN.md's module table.
set(uses_core "")
set(uses_image core)
set(uses_scene core image)
set(uses_shading core scene image)
set(uses_raster core scene shading)
set(uses_ray core scene shading)
set(uses_render core image scene raster ray)
set(uses_tools core image scene shading raster ray render)
set(uses_cli core image scene shading raster ray render tools)

# allowed_<m>: m itself and everything reachable from its row.
foreach(m IN LISTS modules)
  set(allowed ${m})
  set(frontier ${uses_${m}})
  while(frontier)
    list(POP_FRONT frontier next)
    if(NOT next IN_LIST allowed)
      list(APPEND allowed ${next})
      list(APPEND frontier ${uses_${next}})
    endif()
  endwhile()
  set(allowed_${m} ${allowed})
  list(JOIN allowed ", " shown_allowed_${m})
endforeach()

set(violations 0)
set(files_read 0)
foreach(m IN LISTS modules)
  file(GLOB_RECURSE files "${ROOT}/src/${m}/*.cpp" "${ROOT}/src/${m}/*.hpp" "${ROOT}/src/${m}/*.h"
                          "${ROOT}/include/shadelab/${m}/*.hpp" "${ROOT}/include/shadelab/${m}/*.h")
  foreach(file IN LISTS files)
    math(EXPR files_read "${files_read} + 1")
    file(STRINGS "${file}" lines)
    set(line_number 0)
    foreach(line IN LISTS lines)
      math(EXPR line_number "${line_number} + 1")
      if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[\"<](shadelab/)?([a-z_]+)/([^\">]+)[\">]")
        set(target "${CMAKE_MATCH_2}")
        if(target IN_LIST modules AND NOT target IN_LIST allowed_${m})
          file(RELATIVE_PATH shown "${ROOT}" "${file}")
          message("${shown}:${line_number}: module ${m} includes ${CMAKE_MATCH_1}${target}/${CMAKE_MATCH_3}, "
                  "but ${m} may use only ${shown_allowed_${m}} (DESIGN.md)")
          math(EXPR violations "${violations} + 1")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(files_read EQUAL 0)
  message(FATAL_ERROR "no module sources under ${ROOT}/src or ${ROOT}/include/shadelab")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) cross DESIGN.md's module boundaries")
endif()
message(STATUS "${files_read} files: every include stays within DESIGN.md's module graph")
