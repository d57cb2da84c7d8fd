#pragma once
// The version of the program that wrote a result: "0.1.0 (git describe)", recorded in every episode file.

namespace handover {

const char* programVersion();

}  // namespace handover
