# kanegen report: an output folder of kanegen run, match or diagnose as one self-contained HTML page
# (docs/report.md). The page's script draws its plots with uPlot (MIT), pinned in package-lock.json
# and fetched by tools/setup (npm ci); uPlot and the page's own script, style and template are
# compiled into the library, so that the installed kanegen writes the same page anywhere, offline,
# with nothing to look up at run time. Permissive like the rest of the runtime; no GiNaC.
set(KANEGEN_UPLOT_DIR "${PROJECT_SOURCE_DIR}/node_modules/uplot" CACHE PATH "uPlot's npm package (tools/setup: npm ci)")
set(uplot_js "${KANEGEN_UPLOT_DIR}/dist/uPlot.iife.min.js")
# without uPlot the embedding runs at every build (its symbolic second output is never written), so
# that the build takes uPlot in as soon as npm ci has fetched it
set(embed_always "")
if(NOT EXISTS "${uplot_js}")
  message(WARNING "kanegen: no uPlot in ${KANEGEN_UPLOT_DIR} (tools/setup fetches it with npm ci): "
    "kanegen report will say so instead of writing a report")
  set(embed_always ${CMAKE_CURRENT_BINARY_DIR}/report_assets.check)
  set_source_files_properties(${embed_always} PROPERTIES SYMBOLIC TRUE)
endif()
set(embedded
  "uplot_js=${uplot_js}"
  "uplot_css=${KANEGEN_UPLOT_DIR}/dist/uPlot.min.css"
  "uplot_licence=${KANEGEN_UPLOT_DIR}/LICENSE"
  "page_html=${CMAKE_CURRENT_SOURCE_DIR}/assets/page.html"
  "report_js=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js"
  "report_css=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css")
set(embedded_files "")
foreach(entry IN LISTS embedded)
  string(REGEX REPLACE "^[a-z_]+=" "" path "${entry}")
  if(EXISTS "${path}")
    list(APPEND embedded_files "${path}")
  endif()
endforeach()
string(REPLACE ";" "\\;" embedded_arg "${embedded}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp ${embed_always}
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
    -DNAMESPACE=kanegen::report::assets "-DFILES=${embedded_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${embedded_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding uPlot and the report page")

kanegen_runtime_library(report
  src/csv_columns.cpp
  src/json_file.cpp
  src/document.cpp
  src/channels.cpp
  src/stick_figure.cpp
  src/recorded_figure.cpp
  src/simulation_sections.cpp
  src/match_sections.cpp
  src/diagnosis_sections.cpp
  src/spectral_sections.cpp
  src/folder.cpp
  src/page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
)
target_include_directories(kanegen_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kanegen_report PUBLIC nlohmann_json::nlohmann_json kanegen::data PRIVATE kanegen::runtime fmt::fmt)
