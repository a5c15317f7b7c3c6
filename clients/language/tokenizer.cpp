// SimRip — the tokenizer: bytes to words, numbers and clause punctuation (see tokenizer.hpp).
#include "clients/language/tokenizer.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <utility>

namespace simrip::language {
namespace {

constexpr std::array<std::string_view, 21> kNumberWords = {
    "zero",     "one",     "two",     "three",     "four",     "five",     "six",
    "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
    "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsAlpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

std::optional<double> NumberValue(std::string_view word) {
  for (std::size_t i = 0; i < kNumberWords.size(); ++i) {
    if (kNumberWords[i] == word) return static_cast<double>(i);
  }
  if (word.empty() || !IsDigit(word.front())) return std::nullopt;
  double value = 0.0;
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc{} || stop != end) return std::nullopt;
  return value;
}

// "what's" → "what" "is": the grammar only knows full words.
std::vector<std::string> SpellOut(std::string word) {
  while (!word.empty() && word.front() == '\'') word.erase(word.begin());
  while (!word.empty() && word.back() == '\'') word.pop_back();
  if (word == "can't") return {"can", "not"};
  if (word == "won't") return {"will", "not"};
  struct Contraction {
    std::string_view ending;
    std::string_view full;
  };
  static constexpr std::array<Contraction, 7> kContractions = {{{"n't", "not"},
                                                                {"'re", "are"},
                                                                {"'m", "am"},
                                                                {"'ll", "will"},
                                                                {"'ve", "have"},
                                                                {"'d", "would"},
                                                                {"'s", "is"}}};
  for (const Contraction& contraction : kContractions) {
    if (word.size() > contraction.ending.size() && word.ends_with(contraction.ending)) {
      word.resize(word.size() - contraction.ending.size());
      return {std::move(word), std::string(contraction.full)};
    }
  }
  return {std::move(word)};
}

class Splitter {
 public:
  explicit Splitter(std::string_view text) : text_(text) {}

  std::vector<Token> Run() {
    while (at_ < text_.size()) Step();
    EndWord();
    while (!tokens_.empty() && IsPunctuation(tokens_.back())) tokens_.pop_back();
    return std::move(tokens_);
  }

 private:
  static bool IsPunctuation(const Token& token) {
    return token.text == kComma || token.text == kDash;
  }

  bool Next(std::string_view bytes) const { return text_.substr(at_).starts_with(bytes); }
  char Peek(std::size_t ahead) const {
    return at_ + ahead < text_.size() ? text_[at_ + ahead] : '\0';
  }

  void Step() {
    const char c = text_[at_];
    if (Next("—") || Next("–")) {
      Punctuate(kDash);
      at_ += 3;
    } else if (Next("’") || Next("‘")) {
      word_ += '\'';
      at_ += 3;
    } else if (Next("“") || Next("”")) {
      EndWord();
      at_ += 3;
    } else if (c == '-' && Peek(1) == '-') {
      Punctuate(kDash);
      at_ += 2;
    } else {
      StepAscii(c);
      ++at_;
    }
  }

  void StepAscii(char c) {
    const bool in_number = !word_.empty() && IsDigit(word_.front());
    if (c == '.' && in_number && IsDigit(Peek(1))) {
      word_ += c;
    } else if (c == ',' || c == ';' || c == ':' || c == '.' || c == '!') {
      Punctuate(kComma);
    } else if (c == '-' && !word_.empty() && IsAlpha(Peek(1))) {
      word_ += c;  // "left-most"
    } else if (c == '-') {
      Punctuate(kDash);
    } else if (c == '=') {
      EndWord();
      tokens_.push_back(Token{.text = "=", .number = std::nullopt});
    } else if (c == '\'' || IsDigit(c) || static_cast<unsigned char>(c) >= 0x80) {
      word_ += c;
    } else if (IsAlpha(c)) {
      word_ += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      EndWord();  // spaces, '?', quotes, brackets
    }
  }

  // A comma after a comma adds nothing; a dash is the stronger mark of the two.
  void Punctuate(std::string_view mark) {
    EndWord();
    if (tokens_.empty()) return;
    if (IsPunctuation(tokens_.back())) {
      if (mark == kDash) tokens_.back().text = kDash;
      return;
    }
    tokens_.push_back(Token{.text = std::string(mark), .number = std::nullopt});
  }

  void EndWord() {
    if (word_.empty()) return;
    std::string word = std::move(word_);
    word_.clear();
    // "5s", "2.5sec": the number and its unit are two words, but "2nd" is one.
    if (IsDigit(word.front())) {
      const std::size_t unit = word.find_first_not_of("0123456789.");
      if (unit != std::string::npos) {
        const std::string suffix = word.substr(unit);
        if (suffix != "st" && suffix != "nd" && suffix != "rd" && suffix != "th") {
          Add(word.substr(0, unit));
          word = suffix;
        }
      }
    }
    for (std::string& part : SpellOut(std::move(word))) Add(std::move(part));
  }

  void Add(std::string word) {
    if (word.empty()) return;
    std::optional<double> number = NumberValue(word);
    tokens_.push_back(Token{.text = std::move(word), .number = number});
  }

  std::string_view text_;
  std::size_t at_ = 0;
  std::string word_;
  std::vector<Token> tokens_;
};

}  // namespace

std::vector<Token> Tokenize(std::string_view text) { return Splitter(text).Run(); }

}  // namespace simrip::language
