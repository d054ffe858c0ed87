add_library(windbob_core json_reader.cc)
target_include_directories(windbob_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_core PUBLIC nlohmann_json::nlohmann_json)
