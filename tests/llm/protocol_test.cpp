// Verifies the wire formats against the providers' documented request/response shapes:
// OpenAI chat/completions with response_format json_schema, Ollama /api/chat with format,
// Anthropic /v1/messages with one forced tool and x-api-key / anthropic-version headers.
#include "mortar/llm/protocol.hpp"

#include <gtest/gtest.h>

#include "mortar/llm/prompt.hpp"

namespace mortar::llm {
namespace {

using nlohmann::json;

ChatRequest sample() {
  ChatRequest c;
  c.model = "m1";
  c.temperature = 0.2;
  c.system = "SYS";
  c.messages = {{"user", "hello"}};
  c.reply_schema = reply_schema();
  return c;
}

std::string header(const HttpRequest& r, const std::string& name) {
  for (const auto& [k, v] : r.headers) {
    if (k == name) return v;
  }
  return "";
}

TEST(Protocol, Endpoints) {
  EXPECT_EQ(endpoint(Provider::kOpenAi, "http://127.0.0.1:11434/v1/"), "http://127.0.0.1:11434/v1/chat/completions");
  EXPECT_EQ(endpoint(Provider::kOpenAi, "https://generativelanguage.googleapis.com/v1beta/openai/"),
            "https://generativelanguage.googleapis.com/v1beta/openai/chat/completions");
  EXPECT_EQ(endpoint(Provider::kOllama, "http://127.0.0.1:11434"), "http://127.0.0.1:11434/api/chat");
  EXPECT_EQ(endpoint(Provider::kAnthropic, "https://api.anthropic.com"), "https://api.anthropic.com/v1/messages");
  EXPECT_EQ(endpoint(Provider::kAnthropic, "https://api.anthropic.com/v1"), "https://api.anthropic.com/v1/messages");
}

TEST(Protocol, OpenAiRequestCarriesSchemaModelTemperature) {
  const HttpRequest r = make_http_request(Provider::kOpenAi, "http://h/v1", "sk-secret", sample(), 7.0);
  const json b = json::parse(r.body);
  EXPECT_EQ(b["model"], "m1");
  EXPECT_DOUBLE_EQ(b["temperature"].get<double>(), 0.2);
  EXPECT_EQ(b["messages"][0], (json{{"role", "system"}, {"content", "SYS"}}));
  EXPECT_EQ(b["messages"][1]["content"], "hello");
  EXPECT_EQ(b["response_format"]["type"], "json_schema");
  EXPECT_EQ(b["response_format"]["json_schema"]["name"], "mortar_reply");
  EXPECT_EQ(b["response_format"]["json_schema"]["strict"], false);
  EXPECT_EQ(b["response_format"]["json_schema"]["schema"], reply_schema());
  EXPECT_EQ(header(r, "Authorization"), "Bearer sk-secret");
  EXPECT_DOUBLE_EQ(r.timeout_s, 7.0);
  EXPECT_EQ(make_http_request(Provider::kOpenAi, "http://h/v1", "", sample(), 7.0).headers.size(), 2u)
      << "no Authorization header without a key (local servers)";
}

TEST(Protocol, OllamaNativeUsesFormat) {
  const json b = json::parse(make_http_request(Provider::kOllama, "http://h:11434", "", sample(), 5).body);
  EXPECT_EQ(b["format"], reply_schema());
  EXPECT_EQ(b["stream"], false);
  EXPECT_DOUBLE_EQ(b["options"]["temperature"].get<double>(), 0.2);
  // A context window that holds the prompt: never Ollama's small default, larger for a long one.
  EXPECT_EQ(b["options"]["num_ctx"], 8192);
  ChatRequest long_one = sample();
  long_one.system = std::string(60000, 'x');  // about 20,000 tokens at three characters each
  const json l = json::parse(make_http_request(Provider::kOllama, "http://h:11434", "", long_one, 5).body);
  EXPECT_EQ(l["options"]["num_ctx"], 32768);
}

TEST(Protocol, AnthropicForcesOneTool) {
  const HttpRequest r = make_http_request(Provider::kAnthropic, "https://api.anthropic.com", "ak", sample(), 5);
  const json b = json::parse(r.body);
  EXPECT_EQ(b["system"], "SYS");
  EXPECT_EQ(b["messages"].size(), 1u);
  ASSERT_EQ(b["tools"].size(), 1u);
  EXPECT_EQ(b["tools"][0]["name"], "mortar_reply");
  EXPECT_EQ(b["tools"][0]["input_schema"], reply_schema());
  EXPECT_EQ(b["tool_choice"], (json{{"type", "tool"}, {"name", "mortar_reply"}}));
  EXPECT_EQ(header(r, "x-api-key"), "ak");
  EXPECT_EQ(header(r, "anthropic-version"), "2023-06-01");
  EXPECT_EQ(header(r, "Authorization"), "");
}

TEST(Protocol, ExtractsTheReplyObject) {
  const std::string content = R"({"primitives":[{"op":"UNDO"}]})";
  const json oa = {{"choices", {{{"message", {{"role", "assistant"}, {"content", content}}}}}}};
  EXPECT_EQ(*extract_reply(Provider::kOpenAi, oa.dump()), json::parse(content));
  const json fenced = {{"choices", {{{"message", {{"content", "```json\n" + content + "\n```"}}}}}}};
  EXPECT_EQ(*extract_reply(Provider::kOpenAi, fenced.dump()), json::parse(content));
  const json ol = {{"message", {{"role", "assistant"}, {"content", content}}}};
  EXPECT_EQ(*extract_reply(Provider::kOllama, ol.dump()), json::parse(content));
  const json an = {{"content", {{{"type", "text"}, {"text", "ok"}},
                                {{"type", "tool_use"}, {"name", "mortar_reply"}, {"input", json::parse(content)}}}}};
  EXPECT_EQ(*extract_reply(Provider::kAnthropic, an.dump()), json::parse(content));
}

TEST(Protocol, EnvelopeProblemsAreWords) {
  auto e = extract_reply(Provider::kOpenAi, "not json");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().code(), ErrorCode::kBadInput);
  EXPECT_EQ(e.error().message(), "the server's answer is not a JSON object");
  const json bad = {{"choices", {{{"message", {{"content", "Sure! {op: WALL"}}}}}}};
  e = extract_reply(Provider::kOpenAi, bad.dump());
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message(),
            "the reply is not valid JSON at line 1, column 1: syntax error while parsing value - invalid literal "
            "(it begins: \"Sure! {op: WALL\")");
  e = extract_reply(Provider::kAnthropic, R"({"content": []})");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message(), "the answer has no call of the tool mortar_reply");
  EXPECT_EQ(error_text(R"({"error": {"message": "rate limited"}})"), "rate limited");
}

}  // namespace
}  // namespace mortar::llm
