// The RPC00B text sidecar (see rpc_io.h).
#include "io/rpc_io.h"

#include <cstdio>

#include "ba/model/units.h"
#include "io/number_format.h"

namespace boresight::io {

std::string RpcText(const RpcModel& m) {
  std::string out;
  auto line = [&out](const std::string& key, double value) {
    out += key + ": " + FormatNumber(value) + "\n";
  };
  line("LINE_OFF", m.line_off);
  line("SAMP_OFF", m.samp_off);
  line("LAT_OFF", m.lat_off_rad * kRadToDeg);
  line("LONG_OFF", m.lon_off_rad * kRadToDeg);
  line("HEIGHT_OFF", m.height_off_m);
  line("LINE_SCALE", m.line_scale);
  line("SAMP_SCALE", m.samp_scale);
  line("LAT_SCALE", m.lat_scale_rad * kRadToDeg);
  line("LONG_SCALE", m.lon_scale_rad * kRadToDeg);
  line("HEIGHT_SCALE", m.height_scale_m);
  for (const auto& [key, c] :
       {std::pair<const char*, const RpcCoefficients*>{"LINE_NUM_COEFF", &m.line_num},
        {"LINE_DEN_COEFF", &m.line_den},
        {"SAMP_NUM_COEFF", &m.samp_num},
        {"SAMP_DEN_COEFF", &m.samp_den}})
    for (int i = 0; i < 20; ++i)
      line(std::string(key) + "_" + std::to_string(i + 1), (*c)[i]);
  return out;
}

std::string RpcFileStem(const std::string& id) {
  auto plain = [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '.' || c == '_' || c == '-';
  };
  std::string out;
  for (size_t i = 0; i < id.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(id[i]);
    if (plain(c) && !(i == 0 && c == '.')) {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof(buf), "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace boresight::io
