// SPDX-License-Identifier: GPL-3.0-or-later
#include "ngrampredictor.h"

#include <algorithm>

namespace quadrobot::textpred {

NgramPredictor::NgramPredictor()
    : NgramPredictor(Params{}) {}

NgramPredictor::NgramPredictor(Params params)
    : m_params(params) {}

void NgramPredictor::resetShown() {
    m_shown.clear();
    m_haveLast = false;
}

double NgramPredictor::score(const std::string &word, const std::vector<std::string> &domainContext,
                             const std::vector<std::string> &generalContext) const {
    const double wg = m_general ? m_params.generalWeight : 0.0;
    double p = 0.0;
    if (m_domain) {
        double pd = m_domain->probability(word, domainContext, m_params.discount);
        if (m_learning && m_learning->totalWords() > 0) {
            // The learning store is a second domain source of the same kind, pooled by size
            // (what adding its counts to the domain model would do, without touching the
            // shipped model) but never below learningShare, so what this user types counts.
            const double nd = static_cast<double>(m_domain->totalWords());
            const double nl = static_cast<double>(m_learning->totalWords());
            const double share = std::max(nl / (nd + nl), m_params.learningShare);
            pd = (1.0 - share) * pd +
                 share * m_learning->probability(word, domainContext, m_params.discount);
        }
        p += (1.0 - wg) * pd;
    }
    if (m_general)
        p +=
            (m_domain ? wg : 1.0) * m_general->probability(word, generalContext, m_params.discount);
    return p;
}

std::vector<std::string> NgramPredictor::predict(const Sentence &context, const std::string &prefix,
                                                 std::size_t count) {
    // Same word as last call, one more letter typed: what was offered before and not taken
    // is not the word (the user would have chosen it), so it makes room for others.
    if (m_haveLast && context == m_lastContext && prefix == m_lastPrefix)
        return m_lastPredictions;
    const bool sameWord = m_haveLast && context == m_lastContext &&
                          prefix.size() > m_lastPrefix.size() &&
                          prefix.compare(0, m_lastPrefix.size(), m_lastPrefix) == 0;
    if (!sameWord)
        m_shown.clear();
    else if (!m_params.repeatSuggestions)
        m_shown.insert(m_lastPredictions.begin(), m_lastPredictions.end());

    // The evaluation and the TextHandler pass the sentence's words within the model's
    // window; fewer than cardinality-1 words means the sentence start is inside the window,
    // and the domain models know what follows it (NgramModel::kSentenceStart).
    const int cardinality = m_domain ? m_domain->cardinality() : 1;
    std::vector<std::string> domainContext;
    if (static_cast<int>(context.size()) < cardinality - 1)
        domainContext.emplace_back(NgramModel::kSentenceStart);
    domainContext.insert(domainContext.end(), context.begin(), context.end());

    // A general model that knows sentence starts gets them too; Presage's does not.
    const Sentence &generalContext =
        m_general && m_general->knowsSentenceStart() ? domainContext : context;
    std::vector<std::string> candidates;
    if (m_domain)
        m_domain->candidates(domainContext, prefix, m_params.topWords, &candidates);
    if (m_learning)
        m_learning->candidates(domainContext, prefix, m_params.topWords, &candidates);
    // The general model proposes words only once a letter narrows them down: without one,
    // its literature-book favourites ("the", "of") would crowd out the domain's words.
    if (m_general && (!prefix.empty() || !m_domain))
        m_general->candidates(generalContext, prefix, m_params.topWords, &candidates,
                              m_params.generalCandidates);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

    std::vector<std::pair<double, const std::string *>> scored;
    scored.reserve(candidates.size());
    for (const auto &w : candidates) {
        if (w == NgramModel::kSentenceStart || m_shown.count(w))
            continue;
        scored.emplace_back(score(w, domainContext, generalContext), &w);
    }
    const std::size_t keep = std::min(count, scored.size());
    std::partial_sort(scored.begin(), scored.begin() + static_cast<long>(keep), scored.end(),
                      [](const auto &a, const auto &b) {
                          return a.first != b.first ? a.first > b.first : *a.second < *b.second;
                      });
    std::vector<std::string> out;
    for (std::size_t i = 0; i < keep; ++i)
        out.push_back(*scored[i].second);

    if (out.size() < count && m_words && !prefix.empty()) {
        std::unordered_set<std::string> exclude = m_shown;
        exclude.insert(out.begin(), out.end());
        for (auto &w : m_words->complete(prefix, count - out.size(), exclude))
            out.push_back(std::move(w));
    }

    m_lastContext = context;
    m_lastPrefix = prefix;
    m_lastPredictions = out;
    m_haveLast = true;
    return out;
}

void NgramPredictor::learnSentence(const Sentence &sentence) {
    if (m_learning)
        m_learning->addSentence(sentence);
    else if (m_domain)
        m_domain->addSentence(sentence);
    resetShown();
}

} // namespace quadrobot::textpred
