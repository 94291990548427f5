// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ngrammodel.h"
#include "wordlist.h"
#include "wordpredictor.h"

#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

namespace quadrobot::textpred {

/// Quadrobot's own predictor on top of the Presage-format n-gram models (docs/text-prediction.md).
/// It scores every candidate word w with
///   P(w | h) = (1 - generalWeight) * P_domain(w | h) + generalWeight * P_general(w | h)
/// where the domain estimate is interpolated Kneser-Ney over the specialized topic model plus
/// what the user typed, and the general one a broad English model (SphinxModel: CMU Sphinx's
/// US English trigram model; or NgramModel over Presage's standard model), so that words and
/// contexts the domain never saw can still be predicted. Words no model knows come
/// from a plain word list, shortest first. Words already offered for the current word and
/// passed over are not offered again (Presage's REPEAT_SUGGESTIONS=no, made explicit).
class NgramPredictor : public WordPredictor {
public:
    struct Params {
        /// Weight of the general model. 0.2 was best of 0/0.01/0.05/0.2/0.4 on held-out
        /// folds (docs); it is close to the share of new words among the corpus words
        /// (430 types / 1656 tokens = 0.26), the Witten-Bell estimate of "a word not seen".
        /// With the Sphinx general model, nested cross-validation (predict-eval --tune)
        /// picked 0.2-0.4 inside the training folds and scored the same (26.40 vs 26.44%).
        double generalWeight = 0.2;
        /// Absolute discount D of Kneser-Ney; 0.75 is Chen & Goodman's recommended value and
        /// was the best of 0.5/0.75/0.9 on held-out folds.
        double discount = 0.75;
        /// Most frequent words that are candidates when no letter is typed. 50 covers the
        /// words that make up 60% of the medical corpus; more only costs time.
        std::size_t topWords = 50;
        /// Least weight of the user's learned counts against the domain model once anything
        /// was learned: pooling by size alone (about 1% after a few statements) would let
        /// the shipped model drown what this user keeps typing (thesis 2.3.2). 0.2 was best
        /// of 0/0.1/0.2/0.3/0.5 with --learn on 5 folds (30.4% vs 30.5% pooled by size).
        double learningShare = 0.2;
        /// Words of the general model scored per typed prefix, the most frequent ones. The
        /// first letter matches some 700 standard-model words (thousands of Sphinx's);
        /// scoring them all was the slowest keystroke (2 ms CPU at p99). 50, 100 and all
        /// gave the same 5-fold TPOC with the standard model (30.90%); 100 keeps a margin.
        /// 0: all.
        std::size_t generalCandidates = 100;
        /// Offer a word again after it was shown and passed over for the same word.
        bool repeatSuggestions = false;
    };

    NgramPredictor();
    explicit NgramPredictor(Params params);

    /// The model the user's domain is described by (specialized or adapted). Owned by the
    /// caller; learnSentence() adds to it, so give it a copy if the original must not change.
    void setDomainModel(NgramModel *model) { m_domain = model; }
    void setGeneralModel(const LanguageModel *model) { m_general = model; }
    void setWordList(const WordList *words) { m_words = words; }
    /// Counts learned online go into this model instead of the domain model (the user's
    /// learning store, kept apart from the shipped model).
    void setLearningModel(NgramModel *model) { m_learning = model; }
    const Params &params() const { return m_params; }

    std::vector<std::string> predict(const Sentence &context, const std::string &prefix,
                                     std::size_t count) override;
    void learnSentence(const Sentence &sentence) override;
    std::string name() const override { return "quadrobot"; }

    /// Forgets what was offered for the current word.
    void resetShown();

private:
    double score(const std::string &word, const std::vector<std::string> &domainContext,
                 const std::vector<std::string> &generalContext) const;

    Params m_params;
    NgramModel *m_domain = nullptr;
    NgramModel *m_learning = nullptr;
    const LanguageModel *m_general = nullptr;
    const WordList *m_words = nullptr;

    // What was offered for the word being typed.
    Sentence m_lastContext;
    std::string m_lastPrefix;
    std::vector<std::string> m_lastPredictions;
    std::unordered_set<std::string> m_shown;
    bool m_haveLast = false;
};

} // namespace quadrobot::textpred
