#include "firmware/host/calibration_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace botlab::firmware {

namespace {
template <class T>
void emit_array(std::ostringstream& os, const char* key, const std::array<T, 3>& a, const char* comment) {
  os << key << ": [";
  for (std::size_t i = 0; i < 3; ++i) os << (i ? ", " : "") << std::setprecision(9) << a[i];
  os << "]";
  if (comment[0] != '\0') os << "  # " << comment;
  os << "\n";
}

template <class T>
void read_array(const YAML::Node& root, const char* key, std::array<T, 3>& out, const std::string& source) {
  const YAML::Node n = root[key];
  if (!n) throw CalibrationFileError(source + ": missing key '" + key + "'");
  if (!n.IsSequence() || n.size() != 3)
    throw CalibrationFileError(source + ": '" + key + "' must be a list of 3 numbers");
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      out[i] = n[i].as<T>();
    } catch (const YAML::Exception&) {
      throw CalibrationFileError(source + ": " + key + "[" + std::to_string(i) + "] is not a" +
                                 (std::is_integral_v<T> ? "n integer" : " number") + ": '" + n[i].Scalar() + "'");
    }
  }
}
}  // namespace

std::string calibration_to_yaml(const CalibrationRecord& r) {
  std::ostringstream os;
  os << "# MBot Classic motor calibration (slots: 0 left, 1 right, 2 unused).\n"
        "# duty = slope_pos * v + itrcpt_pos for v >= 0, slope_neg * v + itrcpt_neg for v < 0 (v in rad/s)\n";
  emit_array(os, "motor_polarity", r.motor_polarity, "");
  emit_array(os, "encoder_polarity", r.encoder_polarity, "");
  emit_array(os, "slope_pos", r.slope_pos, "duty per rad/s");
  emit_array(os, "itrcpt_pos", r.itrcpt_pos, ">= 0");
  emit_array(os, "slope_neg", r.slope_neg, "duty per rad/s");
  emit_array(os, "itrcpt_neg", r.itrcpt_neg, "<= 0");
  return os.str();
}

CalibrationRecord calibration_from_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CalibrationFileError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw CalibrationFileError(source + ": expected a YAML map of calibration arrays");
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (k != "motor_polarity" && k != "encoder_polarity" && k != "slope_pos" && k != "itrcpt_pos" &&
        k != "slope_neg" && k != "itrcpt_neg")
      throw CalibrationFileError(source + ": unknown key '" + k + "'");
  }
  CalibrationRecord r;
  read_array(root, "motor_polarity", r.motor_polarity, source);
  read_array(root, "encoder_polarity", r.encoder_polarity, source);
  read_array(root, "slope_pos", r.slope_pos, source);
  read_array(root, "itrcpt_pos", r.itrcpt_pos, source);
  read_array(root, "slope_neg", r.slope_neg, source);
  read_array(root, "itrcpt_neg", r.itrcpt_neg, source);
  return r;
}

void save_calibration_yaml(const std::string& path, const CalibrationRecord& record) {
  std::ofstream f(path);
  if (!f) throw CalibrationFileError(path + ": cannot write");
  f << calibration_to_yaml(record);
  if (!f) throw CalibrationFileError(path + ": write failed");
}

void save_calibration_binary(const std::string& path, const CalibrationRecord& record) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw CalibrationFileError(path + ": cannot write");
  const auto bytes = to_bytes(record);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw CalibrationFileError(path + ": write failed");
}

CalibrationRecord load_calibration(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CalibrationFileError(path + ": cannot open");
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string data = ss.str();
  bool text = true;
  for (unsigned char c : data)
    if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t')) text = false;
  if (data.size() == kCalibrationRecordBytes && !text) {
    auto r = from_bytes(reinterpret_cast<const uint8_t*>(data.data()), data.size());
    if (r) return *r;
  }
  if (!text)
    throw CalibrationFileError(path + ": binary calibration must be exactly 72 bytes, got " +
                               std::to_string(data.size()));
  return calibration_from_yaml(data, path);
}

}  // namespace botlab::firmware
