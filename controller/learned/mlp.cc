#include "controller/learned/mlp.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "controller/common/input_error.h"
#include "controller/common/write_file.h"
#include "controller/learned/model_file.h"

namespace handover {
namespace {

constexpr const char* kMagic = "handover-mlp";
constexpr int kVersion = 1;


}  // namespace

Mlp::Mlp(std::string kind, std::string encoding, std::vector<Layer> layers, Vector input_mean, Vector input_std,
         float output_mean, float output_std)
    : kind_(std::move(kind)), encoding_(std::move(encoding)), layers_(std::move(layers)), input_mean_(std::move(input_mean)),
      input_std_(std::move(input_std)), output_mean_(output_mean), output_std_(output_std) {}

Mlp Mlp::load(const std::string& path, const std::string& expected_kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the model file");
  model_file::readMagic(in, path, kMagic, kVersion);
  std::string kind, encoding;
  std::vector<int> sizes;
  std::vector<float> mean, stdv, out_mean, out_std;
  bool weights = false;
  for (std::string text; !weights && std::getline(in, text);) {
    std::istringstream line(text);
    std::string key;
    line >> key;
    if (key == "kind") line >> kind;
    else if (key == "encoding") line >> encoding;
    else if (key == "layers") {
      for (int s; line >> s;) sizes.push_back(s);
      if (sizes.size() < 2) throw InputError(path, "layers", "expected at least an input and an output size");
      for (int s : sizes)
        if (s < 1 || s > 4096) throw InputError(path, "layers", "a layer of " + std::to_string(s) + " units");
      if (sizes.back() != 1) throw InputError(path, "layers", "expected one output, found " + std::to_string(sizes.back()));
    } else if (key == "input_mean" || key == "input_std") {
      if (sizes.empty()) throw InputError(path, key, "before `layers`");
      (key == "input_mean" ? mean : stdv) = model_file::numbers(line, path, key, sizes.front());
    } else if (key == "output_mean" || key == "output_std") {
      (key == "output_mean" ? out_mean : out_std) = model_file::numbers(line, path, key, 1);
    } else if (key == "weights") {
      weights = true;
    } else if (!key.empty()) {
      throw InputError(path, key, "unknown key");
    }
  }
  if (!weights) throw InputError(path, "weights", "missing (the file ends in its header)");
  if (kind != expected_kind) throw InputError(path, "kind", "a '" + kind + "' model, expected '" + expected_kind + "'");
  if (encoding.empty()) throw InputError(path, "encoding", "missing");
  if (sizes.empty()) throw InputError(path, "layers", "missing");
  if (mean.empty() || stdv.empty() || out_mean.empty() || out_std.empty())
    throw InputError(path, mean.empty() ? "input_mean" : stdv.empty() ? "input_std" : out_mean.empty() ? "output_mean" : "output_std", "missing");
  for (float s : stdv)
    if (!(s > 0)) throw InputError(path, "input_std", "must be positive");
  if (!(out_std[0] > 0)) throw InputError(path, "output_std", "must be positive");

  size_t count = 0;
  for (size_t i = 1; i < sizes.size(); ++i) count += static_cast<size_t>(sizes[i]) * (sizes[i - 1] + 1);
  const std::vector<float> w = model_file::weights(in, path, count);
  std::vector<Layer> layers;
  size_t at = 0;
  for (size_t i = 1; i < sizes.size(); ++i) {
    Layer l;
    model_file::takeLayer(w, at, sizes[i], sizes[i - 1], l.W, l.b, path, static_cast<int>(i));
    layers.push_back(std::move(l));
  }
  return Mlp(kind, encoding, std::move(layers), Eigen::Map<const Vector>(mean.data(), mean.size()),
             Eigen::Map<const Vector>(stdv.data(), stdv.size()), out_mean[0], out_std[0]);
}

void Mlp::save(const std::string& path) const {
  std::ostringstream out;
  out.precision(9);
  out << kMagic << " " << kVersion << "\nkind " << kind_ << "\nencoding " << encoding_ << "\nlayers " << inputs();
  for (const Layer& l : layers_) out << " " << l.W.rows();
  out << "\ninput_mean";
  for (int i = 0; i < inputs(); ++i) out << " " << input_mean_[i];
  out << "\ninput_std";
  for (int i = 0; i < inputs(); ++i) out << " " << input_std_[i];
  out << "\noutput_mean " << output_mean_ << "\noutput_std " << output_std_ << "\nweights\n";
  std::string bytes = out.str();
  for (const Layer& l : layers_) {
    model_file::appendLayer(bytes, l.W, l.b);
  }
  writeWhole(path, bytes);
}

void Mlp::forward(const Matrix& x, Vector& out, std::vector<Matrix>& work) const {
  work.resize(layers_.size() + 1);
  work[0] = ((x.colwise() - input_mean_).array().colwise() / input_std_.array()).matrix();
  for (size_t i = 0; i < layers_.size(); ++i) {
    Matrix& z = work[i + 1];
    z.noalias() = layers_[i].W * work[i];
    z.colwise() += layers_[i].b;
    if (i + 1 < layers_.size()) z = z.cwiseMax(0.0f);
  }
  out = (work.back().row(0).transpose().array() * output_std_ + output_mean_).matrix();
}

}  // namespace handover
