// Physics steps per second of the robot scene: the Panda holding home through SimRobot at 1 kHz. The
// benchmark is the project's yardstick itself (yardstick.h), which every micro-benchmark binary runs.
#include "benchmarks/micro/yardstick.h"

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
