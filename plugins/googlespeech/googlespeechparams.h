// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "googlespeechhandler.h"

#include <QVariantMap>

#include <optional>

namespace quadrobot::plugins {

/// Plugin parameters (googlespeech.json) -> handler parameters; the API key falls back to
/// the GOOGLE_SPEECH_API_KEY environment variable.
std::optional<GoogleSpeechHandler::Params> googleSpeechParams(const QVariantMap &params,
                                                              QString *error);

} // namespace quadrobot::plugins
