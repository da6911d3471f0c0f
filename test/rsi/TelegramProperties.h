// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// What must hold for any datagram given to the telegram parsers: shared by the seeded mutation test and the
// libFuzzer entry point.
#include <cmath>
#include <string>
#include <string_view>

#include <p2pvs/rsi/Telegram.h>

namespace p2pvs::rsi::test
{

inline char lower(char c)
{
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

/*!
  Whether `ipoc` is written in `data` as the text of an IPOC element, found without the parser: some "<ipoc",
  any case, up to its '>', then optional blanks and exactly these digits before the next '<'.
*/
inline bool ipocWrittenIn(std::string_view data, std::uint64_t ipoc)
{
  const std::string digits = std::to_string(ipoc);
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  for (std::size_t i = 0; i + 5 <= data.size(); ++i) {
    if (!(data[i] == '<' && lower(data[i + 1]) == 'i' && lower(data[i + 2]) == 'p' && lower(data[i + 3]) == 'o' &&
          lower(data[i + 4]) == 'c'))
      continue;
    std::size_t j = i + 5;
    if (j >= data.size() || !(blank(data[j]) || data[j] == '>'))
      continue; // "<IPOCX>" is another element
    // Attributes, if any: a quoted value may hold a '>' that does not end the tag (XML allows it, the parser too).
    while (j < data.size() && data[j] != '>') {
      if (data[j] == '"' || data[j] == '\'') {
        const std::size_t close = data.find(data[j], j + 1);
        if (close == std::string_view::npos) {
          j = data.size(); // an unclosed quote: the tag never ends
          break;
        }
        j = close;
      }
      ++j;
    }
    if (j >= data.size())
      continue;
    ++j;
    while (j < data.size() && blank(data[j]))
      ++j;
    std::size_t k = j;
    while (k < data.size() && data[k] >= '0' && data[k] <= '9')
      ++k;
    std::size_t end = k;
    while (end < data.size() && blank(data[end]))
      ++end;
    if (end < data.size() && data[end] == '<') {
      // leading zeros are the same number
      std::string_view written = data.substr(j, k - j);
      while (written.size() > 1 && written[0] == '0')
        written.remove_prefix(1);
      if (written == digits)
        return true;
    }
  }
  return false;
}

inline bool finitePose(const XyzAbc &p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.a) && std::isfinite(p.b) &&
         std::isfinite(p.c);
}

//! Checks every property on one datagram; on failure `why` says which.
inline bool telegramPropertiesHold(std::string_view data, std::string &why)
{
  const auto rob = parseRobotTelegram(data);
  if (rob.ok()) {
    if (data.size() > kMaxTelegramSize)
      return why = "accepted an oversized datagram", false;
    if (!finitePose(rob.telegram.rist) || (rob.telegram.hasSetpoint && !finitePose(rob.telegram.rsol)))
      return why = "accepted a non-finite pose", false;
    for (const double a : rob.telegram.axes)
      if (!std::isfinite(a))
        return why = "accepted a non-finite axis", false;
    if (!ipocWrittenIn(data, rob.telegram.ipoc))
      return why = "accepted an IPOC that is not written in the datagram", false;
    // The reply the endpoint would write parses back with the same IPOC, or is refused as a whole.
    SensorReply reply;
    TelegramType::make("ImFree", reply.type);
    reply.ipoc = rob.telegram.ipoc;
    reply.rkorr = rob.telegram.rist;
    TelegramBuffer buffer;
    const WriteResult w = writeSensorReply(reply, buffer.data(), buffer.size());
    if (w.ok()) {
      const auto back = parseSensorReply(w.view(buffer.data()));
      if (!back.ok() || back.telegram.ipoc != reply.ipoc || !finitePose(back.telegram.rkorr))
        return why = "a reply written for an accepted telegram does not parse back", false;
    } else if (w.error != WriteError::OutOfRange) {
      return why = std::string("the reply to an accepted telegram was refused: ") + toString(w.error), false;
    }
  } else if (rob.error == TelegramError::None) {
    return why = "an error of None on a rejected telegram", false;
  }
  const auto sen = parseSensorReply(data);
  if (sen.ok()) {
    if (!finitePose(sen.telegram.rkorr))
      return why = "accepted a non-finite correction", false;
    if (!ipocWrittenIn(data, sen.telegram.ipoc))
      return why = "accepted a reply IPOC that is not written in the datagram", false;
  }
  return true;
}

} // namespace p2pvs::rsi::test
