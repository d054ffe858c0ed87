cmake_minimum_required(VERSION 3.20)
# Writes a C++ source holding every schema/NNN_*.sql as a raw string literal.
# Called at build time: cmake -DSCHEMA_DIR=... -DOUT=... -P embed_schema.cmake
file(GLOB sql_files ${SCHEMA_DIR}/[0-9][0-9][0-9]_*.sql)
list(SORT sql_files)
set(body "")
set(seen "")
foreach(f ${sql_files})
  get_filename_component(name ${f} NAME)
  string(SUBSTRING ${name} 0 3 version)
  if(version IN_LIST seen)
    message(FATAL_ERROR "two schema files share version ${version}: ${name}")
  endif()
  list(APPEND seen ${version})
  math(EXPR version_num "${version}")
  file(READ ${f} sql)
  string(APPEND body "    {${version_num}, \"${name}\", R\"windbob_sql(${sql})windbob_sql\"},\n")
endforeach()
file(WRITE ${OUT}.tmp
"// Generated from schema/*.sql by embed_schema.cmake. Do not edit.\n"
"#include \"pipeline/store/schema_sql.h\"\n"
"namespace windbob::store {\n"
"const std::vector<SchemaMigration>& schema_migrations() {\n"
"  static const std::vector<SchemaMigration> all = {\n${body}  };\n"
"  return all;\n}\n}  // namespace windbob::store\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
