add_library(windbob_core json_reader.cc version.cc params_hash.cc text_file.cc)
target_include_directories(windbob_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_core PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
# Only version.cc sees the version, so a new commit recompiles one file.
set_source_files_properties(version.cc PROPERTIES
  COMPILE_DEFINITIONS WINDBOB_GIT_VERSION="${WINDBOB_GIT_VERSION}")
