#include "controller/learned/temporal_conv_net.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "controller/common/input_error.h"
#include "controller/common/write_file.h"
#include "controller/learned/model_file.h"

namespace handover {
namespace {

constexpr const char* kMagic = "handover-tcn";
constexpr int kVersion = 1;


struct Shape {
  int kernel, in, out;
};

// Throws for shapes that do not chain from `signals` over `window` steps to one step of one channel.
void checkShapes(const std::vector<Shape>& shapes, int window, int signals, const std::string& source) {
  if (shapes.empty()) throw InputError(source, "layer", "no layers");
  int channels = signals, steps = window;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i];
    const std::string which = "layer " + std::to_string(i + 1);
    if (s.in != channels)
      throw InputError(source, which, "takes " + std::to_string(s.in) + " channels, the layer before gives " + std::to_string(channels));
    if (s.kernel > steps)
      throw InputError(source, which, "a kernel of " + std::to_string(s.kernel) + " over " + std::to_string(steps) + " steps");
    channels = s.out;
    steps -= s.kernel - 1;
  }
  if (steps != 1 || channels != 1)
    throw InputError(source, "layer", "the layers end in " + std::to_string(steps) + " steps of " + std::to_string(channels) +
                                          " channels, not one output");
}

}  // namespace

TemporalConvNet::TemporalConvNet(std::string kind, int window, double period_s, std::vector<Layer> layers, Vector input_mean,
                                 Vector input_std)
    : kind_(std::move(kind)), window_(window), period_(period_s), layers_(std::move(layers)),
      input_mean_(std::move(input_mean)), input_std_(std::move(input_std)) {
  std::vector<Shape> shapes;
  for (const Layer& l : layers_) {
    if (l.kernel < 1 || l.W.cols() % l.kernel != 0 || l.b.size() != l.W.rows()) throw InputError("network", "layer", "malformed layer");
    shapes.push_back({l.kernel, l.inputs(), static_cast<int>(l.W.rows())});
  }
  if (input_std_.size() != input_mean_.size()) throw InputError("network", "input_std", "not one per signal");
  checkShapes(shapes, window_, signals(), "network");
}

size_t TemporalConvNet::weightCount() const {
  size_t n = 0;
  for (const Layer& l : layers_) n += l.W.size() + l.b.size();
  return n;
}

TemporalConvNet TemporalConvNet::load(const std::string& path, const std::string& expected_kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the model file");
  model_file::readMagic(in, path, kMagic, kVersion);
  std::string kind;
  int window = 0, signal_count = 0;
  double period = 0;
  std::vector<float> mean, stdv;
  std::vector<Shape> shapes;
  bool weights = false;
  for (std::string text; !weights && std::getline(in, text);) {
    std::istringstream line(text);
    std::string key;
    line >> key;
    auto integer = [&](int lo, int hi) {
      int v = 0;
      if (!(line >> v) || v < lo || v > hi)
        throw InputError(path, key, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return v;
    };
    if (key == "kind") line >> kind;
    else if (key == "window") window = integer(1, 16);
    else if (key == "signals") signal_count = integer(1, 1024);
    else if (key == "period_s") {
      if (!(line >> period) || !(period > 0) || period > 1) throw InputError(path, key, "expected a period in (0, 1] s");
    } else if (key == "input_mean" || key == "input_std") {
      if (signal_count == 0) throw InputError(path, key, "before `signals`");
      (key == "input_mean" ? mean : stdv) = model_file::numbers(line, path, key, signal_count);
    } else if (key == "layer") {
      std::string type;
      line >> type;
      Shape s{1, 0, 0};
      if (type == "temporal") s.kernel = integer(1, 16);
      else if (type != "pointwise") throw InputError(path, key, "type '" + type + "', expected pointwise or temporal");
      s.in = integer(1, 4096);
      s.out = integer(1, 4096);
      shapes.push_back(s);
    } else if (key == "weights") {
      weights = true;
    } else if (!key.empty()) {
      throw InputError(path, key, "unknown key");
    }
  }
  if (!weights) throw InputError(path, "weights", "missing (the file ends in its header)");
  if (kind != expected_kind) throw InputError(path, "kind", "a '" + kind + "' model, expected '" + expected_kind + "'");
  if (window == 0) throw InputError(path, "window", "missing");
  if (period == 0) throw InputError(path, "period_s", "missing");
  if (signal_count == 0) throw InputError(path, "signals", "missing");
  if (mean.empty() || stdv.empty()) throw InputError(path, mean.empty() ? "input_mean" : "input_std", "missing");
  for (float s : stdv)
    if (!(s > 0)) throw InputError(path, "input_std", "must be positive");
  checkShapes(shapes, window, signal_count, path);

  size_t count = 0;
  for (const Shape& s : shapes) count += static_cast<size_t>(s.out) * (s.kernel * s.in + 1);
  const std::vector<float> w = model_file::weights(in, path, count);
  std::vector<Layer> layers;
  size_t at = 0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i];
    Layer l;
    l.kernel = s.kernel;
    model_file::takeLayer(w, at, s.out, static_cast<Eigen::Index>(s.kernel) * s.in, l.W, l.b, path, static_cast<int>(i + 1));
    layers.push_back(std::move(l));
  }
  return TemporalConvNet(kind, window, period, std::move(layers), Eigen::Map<const Vector>(mean.data(), mean.size()),
                         Eigen::Map<const Vector>(stdv.data(), stdv.size()));
}

void TemporalConvNet::save(const std::string& path) const {
  std::ostringstream out;
  out.precision(9);
  out << kMagic << " " << kVersion << "\nkind " << kind_ << "\nwindow " << window_ << "\nperiod_s " << period_ << "\nsignals "
      << signals() << "\ninput_mean";
  for (int i = 0; i < signals(); ++i) out << " " << input_mean_[i];
  out << "\ninput_std";
  for (int i = 0; i < signals(); ++i) out << " " << input_std_[i];
  for (const Layer& l : layers_) {
    out << "\nlayer ";
    if (l.kernel == 1) out << "pointwise";
    else out << "temporal " << l.kernel;
    out << " " << l.inputs() << " " << l.W.rows();
  }
  out << "\nweights\n";
  std::string bytes = out.str();
  for (const Layer& l : layers_) {
    model_file::appendLayer(bytes, l.W, l.b);
  }
  writeWhole(path, bytes);
}

void TemporalConvNet::forward(const Matrix& x, Vector& logits, std::vector<Matrix>& work) const {
  // Activations are channels x (batch * steps), a window's steps in adjacent columns; work[0..] alternate
  // with one gather buffer per temporal layer.
  const int n = static_cast<int>(x.cols()), c0 = signals();
  work.resize(2 * layers_.size() + 1);
  Matrix& a0 = work[0];
  a0.resize(c0, static_cast<Eigen::Index>(n) * window_);
  for (int i = 0; i < n; ++i)
    a0.middleCols(static_cast<Eigen::Index>(i) * window_, window_) =
        ((Eigen::Map<const Matrix>(x.col(i).data(), c0, window_).colwise() - input_mean_).array().colwise() / input_std_.array()).matrix();
  int steps = window_;
  for (size_t k = 0; k < layers_.size(); ++k) {
    const Layer& l = layers_[k];
    const Matrix& a = work[2 * k];
    Matrix& z = work[2 * k + 2];
    const int in = l.inputs(), out_steps = steps - l.kernel + 1;
    if (l.kernel == 1) {
      z.noalias() = l.W * a;
    } else {
      // Each output step sees `kernel` adjacent input steps, stacked into one column.
      Matrix& g = work[2 * k + 1];
      g.resize(static_cast<Eigen::Index>(l.kernel) * in, static_cast<Eigen::Index>(n) * out_steps);
      for (int i = 0; i < n; ++i)
        for (int p = 0; p < out_steps; ++p)
          g.col(static_cast<Eigen::Index>(i) * out_steps + p) =
              Eigen::Map<const Vector>(a.col(static_cast<Eigen::Index>(i) * steps + p).data(), static_cast<Eigen::Index>(l.kernel) * in);
      z.noalias() = l.W * g;
    }
    z.colwise() += l.b;
    if (k + 1 < layers_.size()) z = z.cwiseMax(0.0f);
    steps = out_steps;
  }
  logits = work.back().row(0).transpose();
}

}  // namespace handover
