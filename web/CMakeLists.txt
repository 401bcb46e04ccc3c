# The WebAssembly decoder: libcobra's decoder sources behind its C ABI (include/cobra/cobra.h), as an ES module
set(COBRA_WASM_OUTPUT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/dist" CACHE PATH "Where the WebAssembly module goes")
# (cobra_decoder.mjs) and its .wasm in web/dist. No threads; SIMD128 for the reconstruction kernel; WebAssembly's own
# exceptions (the decoder reports errors by throwing inside, and JavaScript-emulated ones would cost every call).
add_executable(cobra_decoder_wasm wasm/heap_in_use.c)
target_link_libraries(cobra_decoder_wasm PRIVATE cobra_decoder)
set(cobra_wasm_exports
  _malloc _free _cobra_version_string _cobra_status_name _cobra_last_error
  _cobra_decoder_open _cobra_decoder_close _cobra_decoder_info _cobra_decoder_triangles _cobra_decoder_frames
  _cobra_decoder_segment _cobra_decoder_segment_range _cobra_decoder_preview_columns _cobra_decoder_cluster_count _cobra_decoder_cluster
  _cobra_decoder_clip_count _cobra_decoder_clip _cobra_decoder_find_clip
  _cobra_decoder_texcoord_sets _cobra_decoder_attribute
  _cobra_wasm_heap_in_use)
string(REPLACE ";" "," cobra_wasm_exports "${cobra_wasm_exports}")
# -Oz and emmalloc at link: 6% smaller than -Os with dlmalloc (the decoder makes few, large allocations).
target_link_options(cobra_decoder_wasm PRIVATE
  -Oz -sMALLOC=emmalloc -fwasm-exceptions -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createCobraModule
  -sENVIRONMENT=web,worker -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB -sFILESYSTEM=0
  -sEXPORTED_FUNCTIONS=${cobra_wasm_exports} -sEXPORTED_RUNTIME_METHODS=UTF8ToString)
set_target_properties(cobra_decoder_wasm PROPERTIES OUTPUT_NAME cobra_decoder SUFFIX .mjs
                      RUNTIME_OUTPUT_DIRECTORY ${COBRA_WASM_OUTPUT_DIR})
