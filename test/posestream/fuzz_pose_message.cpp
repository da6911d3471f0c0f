// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz harness of the pose message parser (a datagram from the network): the contract of PoseMessageProperties.h
// on every input. Linked with libFuzzer under P2PVS_LIBFUZZER, otherwise with test/fuzz/MutationDriver.cpp; ctest
// runs it with label fuzz, seeded with the real messages of test/posestream/fuzz_corpus/.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "PoseMessageProperties.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  std::string why;
  if (!p2pvs::posestream::test::poseMessagePropertiesHold(std::string_view(reinterpret_cast<const char *>(data), size),
                                                          why)) {
    std::fprintf(stderr, "property broken: %s\n", why.c_str());
    std::abort();
  }
  return 0;
}
