#pragma once
// The page's parts, compiled in from web/ and web/node_modules/uplot by EmbedAssets.cmake (the
// generated ReportAssets.cpp defines these), so that a report needs nothing at run time.

#include <string_view>

namespace koppla::report::assets {

std::string_view pageTemplate(); // web/report.html.in
std::string_view pageScript();   // web/report.js
std::string_view pageStyle();    // web/report.css
std::string_view uplotScript();  // uPlot's minified IIFE build
std::string_view uplotStyle();   // uPlot's stylesheet
std::string_view uplotLicense(); // uPlot's LICENSE (MIT), shipped inside every page
std::string_view uplotVersion(); // from uPlot's package.json

} // namespace koppla::report::assets
