#include "twin/report_assets.h"

#include <stdexcept>
#include <string>

namespace sampleline::twin {

std::string_view ReportAsset(std::string_view name) {
  for (const messaging::dashboard::Asset& asset : ReportAssets()) {
    if (asset.name == name) return asset.body;
  }
  throw std::logic_error("report.html: " + std::string(name) + " was not embedded at build time");
}

}  // namespace sampleline::twin
