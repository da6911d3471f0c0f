// SPDX-License-Identifier: GPL-2.0-or-later
#include "GlApi.h"

#include <stdexcept>
#include <string>

#include <GL/osmesa.h>

namespace p2pvs
{

void GlApi::load()
{
#define P2PVS_GL_LOAD(ret, name, args)                                                                                 \
  name = reinterpret_cast<ret(*) args>(OSMesaGetProcAddress("gl" #name));                                              \
  if (!name)                                                                                                           \
    throw std::runtime_error("OSMesa does not provide gl" #name);
  P2PVS_GL_FUNCTIONS(P2PVS_GL_LOAD)
#undef P2PVS_GL_LOAD
}

} // namespace p2pvs
