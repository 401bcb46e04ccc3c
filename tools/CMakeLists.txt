add_library(cobra_tool_support STATIC tool_support.cpp)
target_link_libraries(cobra_tool_support PUBLIC cobra CLI11::CLI11)
cobra_target_warnings(cobra_tool_support)

# Procedural animations for the example tool, the tests and the benchmarks.
add_library(cobra_procedural STATIC procedural_animation.cpp)
target_include_directories(cobra_procedural PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cobra_procedural PUBLIC cobra)
cobra_target_warnings(cobra_procedural)

foreach(tool cobra_enc cobra_dec cobra_cat cobra_eval cobra_example)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE cobra cobra_tool_support CLI11::CLI11 nlohmann_json::nlohmann_json)
  cobra_target_warnings(${tool})
endforeach()
target_link_libraries(cobra_example PRIVATE cobra_procedural)
