# st_web: the page (apps/web/index.html, app.js) and its WebAssembly module:
# the viewer's core (st_app, the frame layer, the renderer on WebGL 2) with
# a small C interface that app.js drives. Built by scripts/web.sh.
add_executable(scaletrotter_web web_main.cpp web_app.cpp)
target_link_libraries(scaletrotter_web PRIVATE st_app st_query st_formats st_molecule st_render st_warnings nlohmann_json::nlohmann_json fmt::fmt)
# The page's folder (scripts/web.sh: build/web): the module beside index.html and app.js.
set(ST_WEB_SITE ${PROJECT_SOURCE_DIR}/build/web CACHE PATH "where the page is written")
set_target_properties(scaletrotter_web PROPERTIES OUTPUT_NAME scaletrotter SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${ST_WEB_SITE})
target_link_options(scaletrotter_web PRIVATE
  -sMAX_WEBGL_VERSION=2 -sMIN_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB -sINITIAL_MEMORY=64MB
  -sMODULARIZE=1 -sEXPORT_NAME=createScaleTrotter -sENVIRONMENT=web,worker
  -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString
  -sEXPORTED_FUNCTIONS=_malloc,_free,_main
  -sTOTAL_STACK=1MB)
# The page itself, beside the module.
foreach(f index.html app.js gen_worker.js)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${f} ${ST_WEB_SITE}/${f} COPYONLY)
endforeach()
