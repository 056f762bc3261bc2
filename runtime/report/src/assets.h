// the files compiled into the report library (cmake/EmbedFiles.cmake): uPlot's script, style and
// licence (empty when the build found no uPlot), the page's template, script and style
#pragma once

namespace kanegen::report::assets {

extern const char uplot_js[];
extern const char uplot_css[];
extern const char uplot_licence[];
extern const char page_html[];
extern const char report_js[];
extern const char report_css[];

}  // namespace kanegen::report::assets
