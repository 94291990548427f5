// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sippuffhandler.h"

#include <QVariantMap>

#include <optional>

namespace quadrobot::sippuff {

/// Reads a vendor/product id or usage page: "0x04d8", "04d8h" is not accepted, "1240" is
/// decimal, "" is 0 (any). Returns nullopt for text that is not a 16-bit number.
std::optional<std::uint16_t> parseUsbId(const QString &text);

/// Builds handler parameters from the plugin's (typed, defaulted) configuration values.
/// Returns nullopt and sets *error naming the parameter when one cannot be used.
std::optional<SipPuffHandler::Params> sipPuffParamsFromConfig(const QVariantMap &params,
                                                              QString *error);

} // namespace quadrobot::sippuff
