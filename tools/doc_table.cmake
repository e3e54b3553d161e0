# cmake -DDOC=docs/conventions.md -DTABLE=FILE -DBEGIN=MARKER -DEND=MARKER -P tools/doc_table.cmake:
# replaces what DOC holds between the lines BEGIN and END with the text of TABLE (`make docs`).
file(READ ${DOC} doc)
file(READ ${TABLE} table)
string(FIND "${doc}" "${BEGIN}\n" a)
string(FIND "${doc}" "${END}" b)
if(a EQUAL -1 OR b EQUAL -1 OR b LESS a)
  message(FATAL_ERROR "${DOC}: no '${BEGIN}' ... '${END}' block")
endif()
string(LENGTH "${BEGIN}\n" n)
math(EXPR a "${a} + ${n}")
string(SUBSTRING "${doc}" 0 ${a} head)
string(SUBSTRING "${doc}" ${b} -1 tail)
file(WRITE ${DOC} "${head}${table}${tail}")
