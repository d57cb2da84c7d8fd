#pragma once
// What the learned models' files share (mlp.h, temporal_conv_net.h): a first line naming the format and
// its version, header lines of numbers, then exactly the float32 weights the header's shapes need, each
// layer's W row-major then b. Every failure is an InputError naming the file and the key.
#include <Eigen/Core>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace handover::model_file {

// The first line must be "<magic> <version>".
void readMagic(std::istream& in, const std::string& path, const std::string& magic, int version);
// The rest of `line`: exactly n finite numbers.
std::vector<float> numbers(std::istringstream& line, const std::string& path, const std::string& key, size_t n);
// Exactly `count` float32 up to the end of the file.
std::vector<float> weights(std::istream& in, const std::string& path, size_t count);
// W (out x in, row-major in the file) and b from `w` at `at`, which moves past them.
void takeLayer(const std::vector<float>& w, size_t& at, Eigen::Index out, Eigen::Index in, Eigen::MatrixXf& W, Eigen::VectorXf& b,
               const std::string& path, int layer);
void appendLayer(std::string& bytes, const Eigen::MatrixXf& W, const Eigen::VectorXf& b);

}  // namespace handover::model_file
