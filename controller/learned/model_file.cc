#include "controller/learned/model_file.h"

#include <cmath>

#include "controller/common/input_error.h"

namespace handover::model_file {

void readMagic(std::istream& in, const std::string& path, const std::string& magic, int version) {
  std::string first, found;
  int v = 0;
  std::getline(in, first);
  std::istringstream head(first);
  head >> found >> v;
  if (found != magic) throw InputError(path, "", "not a " + magic + " model file");
  if (v != version) throw InputError(path, "version", "version " + std::to_string(v) + " (this program reads " + std::to_string(version) + ")");
}

std::vector<float> numbers(std::istringstream& line, const std::string& path, const std::string& key, size_t n) {
  std::vector<float> v;
  float x;
  while (line >> x) v.push_back(x);
  if (v.size() != n) throw InputError(path, key, "expected " + std::to_string(n) + " numbers, found " + std::to_string(v.size()));
  for (float f : v)
    if (!std::isfinite(f)) throw InputError(path, key, "not a finite number");
  return v;
}

std::vector<float> weights(std::istream& in, const std::string& path, size_t count) {
  std::vector<float> w(count);
  in.read(reinterpret_cast<char*>(w.data()), static_cast<std::streamsize>(count * sizeof(float)));
  const size_t got = static_cast<size_t>(in.gcount()) / sizeof(float);
  if (got != count)
    throw InputError(path, "weights", "truncated: " + std::to_string(got) + " of the " + std::to_string(count) + " weights the layers need");
  if (in.peek() != std::char_traits<char>::eof()) throw InputError(path, "weights", "more bytes than the layers need");
  return w;
}

void takeLayer(const std::vector<float>& w, size_t& at, Eigen::Index out, Eigen::Index in, Eigen::MatrixXf& W, Eigen::VectorXf& b,
               const std::string& path, int layer) {
  W = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(w.data() + at, out, in);
  at += static_cast<size_t>(out * in);
  b = Eigen::Map<const Eigen::VectorXf>(w.data() + at, out);
  at += static_cast<size_t>(out);
  if (!W.allFinite() || !b.allFinite()) throw InputError(path, "weights", "layer " + std::to_string(layer) + " holds a non-finite weight");
}

void appendLayer(std::string& bytes, const Eigen::MatrixXf& W, const Eigen::VectorXf& b) {
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = W;
  bytes.append(reinterpret_cast<const char*>(rows.data()), rows.size() * sizeof(float));
  bytes.append(reinterpret_cast<const char*>(b.data()), b.size() * sizeof(float));
}

}  // namespace handover::model_file
