# SPDX-License-Identifier: BSD-3-Clause
# cmake -DIN=file -DOUT=header -DNAME=identifier -P EmbedText.cmake
# Writes a header holding the text of IN as `inline constexpr char NAME[]`,
# so a file that is edited as itself (a Python script) ships inside the binary.
file(READ "${IN}" content)
string(FIND "${content}" ")EMBEDDED\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )EMBEDDED\"")
endif()
get_filename_component(source "${IN}" NAME)
file(WRITE "${OUT}.tmp" "#pragma once\n// Generated from ${source} at build time; edit that file, not this one.\nnamespace qv {\ninline constexpr char ${NAME}[] = R\"EMBEDDED(${content})EMBEDDED\";\n}\n")
file(RENAME "${OUT}.tmp" "${OUT}")
