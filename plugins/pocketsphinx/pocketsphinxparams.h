// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "pocketsphinxhandler.h"

#include <QVariantMap>

#include <optional>

namespace quadrobot::plugins {

/// The default keyword threshold exponent for keywords "thresholds" does not name: 1e-20
/// is the middle of the range PocketSphinx's documentation suggests (1e-50 .. 1e-5) for
/// single words.
inline constexpr double kDefaultThresholdExponent = -20.0;

/// Turns the plugin parameters (pocketsphinx.json) into handler parameters; returns nothing
/// and sets *error ("keywords: ...") when they cannot be used.
std::optional<PocketSphinxHandler::Params> pocketSphinxParams(const QVariantMap &params,
                                                              QString *error);

/// Parses "word=PH O NES; word2=..." pronunciations.
std::optional<QMap<QString, QString>> parsePronunciations(const QString &text, QString *error);

} // namespace quadrobot::plugins
