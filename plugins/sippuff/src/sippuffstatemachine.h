// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/command.h"

#include <QMap>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::sippuff {

enum class Breath { Sip, Puff };

/// Maps "n sips" / "n puffs" to a command (thesis 3.5.1: 1 sip -> moveForward, 2 sips ->
/// moveBackward, 1 puff -> selectCurrent by default).
class CommandTable {
public:
    /// The thesis mapping.
    static CommandTable defaults();
    /// Parses "sip1=moveForward, sip2=moveBackward, puff1=selectCurrent". Returns nullopt
    /// and sets *error (naming the bad entry) on a syntax error or unknown command.
    static std::optional<CommandTable> parse(const QString &text, QString *error);

    void set(Breath breath, int count, CommandType command);
    std::optional<CommandType> lookup(Breath breath, int count) const;
    /// The largest count with a command for \a breath (0 if none): reaching it ends the
    /// state at once, there is nothing longer to wait for.
    int maxCount(Breath breath) const;
    QString toString() const;

private:
    QMap<int, CommandType> m_sip;
    QMap<int, CommandType> m_puff;
};

/// Tuning of the state machine (all times in ms).
struct SipPuffTiming {
    /// A press shorter than this is ignored. Origin Instruments ship the Breeze with
    /// pressure thresholds, not a minimum duration; 60 ms rejects the twitches a user's
    /// swallowing or speaking causes while a deliberate sip lasts well over 100 ms.
    int acceptanceMs = 60;
    /// A press of the other kind starting this soon after a release is ignored: thesis
    /// 5.2.2 saw users produce a puff right after their sips (the breath rebounds).
    int debounceMs = 250;
    /// Quiet time that ends a SipState/PuffState and issues its command (thesis fig. 3.5,
    /// "state internal timer"). 600 ms leaves room for a double sip at a relaxed pace.
    int quietMs = 600;
};

/// The Sip/Puff state machine of thesis fig. 3.5: Neutral, SipState and PuffState. A state
/// counts its accepted events; it is left by the other event or by the quiet timer, and
/// onExit turns the count into a command through the CommandTable, then resets the count.
/// Free of hardware and clocks: callers pass monotonic milliseconds.
class SipPuffStateMachine {
public:
    enum class State { Neutral, SipState, PuffState };

    SipPuffStateMachine(CommandTable table, SipPuffTiming timing);

    /// The button of \a breath went down / up at \a nowMs. Returns the commands issued.
    std::vector<CommandType> press(Breath breath, std::int64_t nowMs);
    std::vector<CommandType> release(Breath breath, std::int64_t nowMs);
    /// Lets time pass: ends a state whose quiet timer elapsed.
    std::vector<CommandType> advance(std::int64_t nowMs);
    /// When advance() must be called next (ms), if a state is waiting.
    std::optional<std::int64_t> deadline() const;

    State state() const { return m_state; }
    int count() const { return m_count; }
    /// Presses ignored since construction, by reason (for the log and the benchmark).
    int rejectedShort() const { return m_rejectedShort; }
    int rejectedDebounce() const { return m_rejectedDebounce; }

private:
    void onExit(std::vector<CommandType> &out);
    void accept(Breath breath, std::int64_t nowMs, std::vector<CommandType> &out);

    CommandTable m_table;
    SipPuffTiming m_timing;
    State m_state = State::Neutral;
    int m_count = 0;
    std::int64_t m_lastAcceptedMs = 0;
    struct Button {
        std::optional<std::int64_t> downSince; ///< set while the press is being considered
        bool ignored = false;                  ///< this press was rejected by debounce
    };
    Button m_sip;
    Button m_puff;
    std::optional<Breath> m_lastReleased;
    std::int64_t m_lastReleaseMs = 0;
    int m_rejectedShort = 0;
    int m_rejectedDebounce = 0;
};

} // namespace quadrobot::sippuff
