#include "vda5050/memory_link.hpp"

#include <algorithm>
#include <utility>

namespace agvroute::vda5050 {

bool topic_matches(const std::string& filter, const std::string& topic) {
  std::size_t f = 0, t = 0;
  while (f < filter.size()) {
    const std::size_t fe = std::min(filter.find('/', f), filter.size());
    const std::string level = filter.substr(f, fe - f);
    if (level == "#") return true;
    if (t > topic.size()) return false;
    const std::size_t te = std::min(topic.find('/', t), topic.size());
    if (level != "+" && level != topic.substr(t, te - t)) return false;
    f = fe + 1;
    t = te + 1;
    if (fe == filter.size()) return te == topic.size();
  }
  return t > topic.size();
}

class MemoryHub::Client final : public Link {
 public:
  Client(MemoryHub& hub, int id) : hub_(hub), id_(id) {}
  ~Client() override {
    if (hub_.clients_.size() > static_cast<std::size_t>(id_)) hub_.clients_[id_] = nullptr;
  }
  bool publish(const std::string& topic, const std::string& payload, int, bool retained) override {
    if (hub_.dropped_[id_]) return false;
    hub_.publish(id_, {topic, payload}, retained);
    return true;
  }
  void subscribe(const std::string& filter, int) override {
    hub_.subscribers_.push_back({id_, filter});
    for (const Message& m : hub_.retained_)
      if (topic_matches(filter, m.topic)) inbox_.push_back(m);
  }
  std::vector<Message> take() override { return std::exchange(inbox_, {}); }
  std::vector<Message> inbox_;

 private:
  MemoryHub& hub_;
  int id_;
};

MemoryHub::MemoryHub() = default;
MemoryHub::~MemoryHub() = default;

std::unique_ptr<Link> MemoryHub::connect(const LastWill* will) {
  const int id = static_cast<int>(clients_.size());
  auto client = std::make_unique<Client>(*this, id);
  clients_.push_back(client.get());
  dropped_.push_back(false);
  wills_.push_back(will ? *will : LastWill{});
  has_will_.push_back(will != nullptr);
  return client;
}

void MemoryHub::publish(int client, Message message, bool retained) {
  published_.push_back(message);
  if (retained) {
    auto it = std::find_if(retained_.begin(), retained_.end(), [&](const Message& m) { return m.topic == message.topic; });
    if (it != retained_.end()) *it = message;
    else retained_.push_back(message);
  }
  queue_.emplace_back(client, std::move(message));
}

int MemoryHub::deliver() {
  int delivered = 0;
  auto queue = std::exchange(queue_, {});
  for (const auto& [sender, message] : queue)
    for (const Subscriber& s : subscribers_)
      if (!dropped_[s.client] && clients_[s.client] && topic_matches(s.filter, message.topic)) {
        clients_[s.client]->inbox_.push_back(message);
        ++delivered;
      }
  return delivered;
}

void MemoryHub::drop(int client) {
  if (dropped_[client]) return;
  dropped_[client] = true;
  if (has_will_[client]) publish(client, {wills_[client].topic, wills_[client].payload}, wills_[client].retained);
}

}  // namespace agvroute::vda5050
