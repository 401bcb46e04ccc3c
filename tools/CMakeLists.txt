add_library(cobra_tool_support STATIC tool_support.cpp)
target_link_libraries(cobra_tool_support PUBLIC cobra CLI11::CLI11)
cobra_target_warnings(cobra_tool_support)

foreach(tool cobra_enc cobra_dec)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE cobra cobra_tool_support CLI11::CLI11 nlohmann_json::nlohmann_json)
  cobra_target_warnings(${tool})
endforeach()
