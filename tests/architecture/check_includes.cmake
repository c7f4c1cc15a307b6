# Reads every '#include "..."' line of the project's modules and fails when a
# module includes one it must never use (docs/ARCHITECTURE.md). Run as
#   cmake -DROOT=<source tree> -P check_includes.cmake
# Each rule: "folder|prefix,prefix,...": the include prefixes its files must not name.
# python/ (the bindings) may use every module and no module may use it.
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_includes.cmake")
endif()

set(rules
  "core|geometry/,maps/,constraints/,dlm/,planning/,guidance/,render/,speech/,python/"
  "geometry|maps/,constraints/,dlm/,planning/,guidance/,render/,speech/,python/"
  "maps|constraints/,dlm/,planning/,guidance/,render/,speech/,python/"
  "constraints|dlm/,planning/,guidance/,render/,speech/,python/"
  "render|constraints/,dlm/,planning/,guidance/,speech/,python/"
  "dlm|maps/,constraints/,planning/,guidance/,render/,speech/,python/"
  "dlm/text|dlm/synthetic/,dlm/model/,dlm/training/"
  "dlm/model|dlm/synthetic/,dlm/training/"
  "dlm/synthetic|dlm/model/,dlm/training/"
  "planning|dlm/synthetic/,dlm/training/,guidance/,render/,speech/,python/"
  "guidance|python/"
  "examples|python/"
  "benchmarks|python/"
  "tests|python/"
  "speech|geometry/,maps/,constraints/,dlm/,planning/,guidance/,render/,python/")

set(violations 0)
set(checked 0)
foreach(rule ${rules})
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 folder)
  list(GET parts 1 forbidden)
  string(REPLACE "," ";" forbidden "${forbidden}")
  file(GLOB_RECURSE files "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.cpp")
  foreach(f ${files})
    math(EXPR checked "${checked} + 1")
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([^\"]+)\".*" "\\1" target "${line}")
      foreach(prefix ${forbidden})
        string(FIND "${target}" "${prefix}" at)
        if(at EQUAL 0)
          file(RELATIVE_PATH rel "${ROOT}" "${f}")
          message(SEND_ERROR "${rel} includes \"${target}\": ${folder}/ must never use ${prefix}")
          math(EXPR violations "${violations} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no source files under ${ROOT}: wrong ROOT?")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) break the module rules (docs/ARCHITECTURE.md)")
endif()
message(STATUS "module rules hold: ${checked} files checked")
