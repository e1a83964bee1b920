#include "vda5050/mqtt_link.hpp"

#include <atomic>
#include <mutex>
#include <utility>

#include <fmt/format.h>
#include <mqtt/async_client.h>

#include "util/errors.hpp"

namespace agvroute::vda5050 {

std::string paho_uri(const std::string& broker) {
  for (const char* scheme : {"mqtt://", "tcp://"})
    if (broker.rfind(scheme, 0) == 0 && broker.size() > std::string(scheme).size())
      return "tcp://" + broker.substr(std::string(scheme).size());
  fail_input("--broker", fmt::format("\"{}\" is not mqtt://HOST:PORT", broker));
}

namespace {

// Messages published while the connection is down are kept (up to kBuffered) and sent, in
// order, once it is back: the reports of a vehicle are not lost to a broker restart.
constexpr int kBuffered = 100'000;
mqtt::create_options buffering() {
  mqtt::create_options options(MQTTVERSION_3_1_1, kBuffered);
  options.set_send_while_disconnected(true, false);
  return options;
}

class MqttLink final : public Link {
 public:
  explicit MqttLink(const MqttOptions& o) : client_(paho_uri(o.broker), o.client_id, buffering(), nullptr) {
    options_.set_clean_session(true);
    options_.set_keep_alive_interval(5);
    options_.set_automatic_reconnect(1, 8);
    options_.set_connect_timeout(o.connect_timeout_s);
    if (o.will) options_.set_will(mqtt::will_options(o.will->topic, o.will->payload, o.will->qos, o.will->retained));
    client_.set_message_callback([this](mqtt::const_message_ptr m) {
      std::lock_guard lock(mutex_);
      inbox_.push_back({m->get_topic(), m->get_payload_str()});
    });
    client_.set_connected_handler([this](const std::string&) {
      // Called on the first connection too: only later ones count as a reconnection.
      if (connected_once_.exchange(true)) {
        resubscribe();
        ++reconnections_;
      }
    });
    broker_ = o.broker;
    try {
      connecting_ = client_.connect(options_);
    } catch (const mqtt::exception& e) {
      fail_input("--broker", fmt::format("cannot connect to {}: {}", o.broker, e.what()));
    }
  }
  // Waits for the connection begun in the constructor.
  void wait_connected() {
    try {
      connecting_->wait();
    } catch (const mqtt::exception& e) {
      fail_input("--broker", fmt::format("cannot connect to {}: {}", broker_, e.what()));
    }
    connected_once_ = true;
  }
  ~MqttLink() override {
    try {
      if (client_.is_connected()) client_.disconnect()->wait_for(std::chrono::seconds(2));
    } catch (const mqtt::exception&) {
    }
  }

  bool publish(const std::string& topic, const std::string& payload, int qos, bool retained) override {
    try {
      client_.publish(topic, payload.data(), payload.size(), qos, retained);
      return true;
    } catch (const mqtt::exception&) {
      return false;
    }
  }
  void subscribe(const std::string& filter, int qos) override {
    {
      std::lock_guard lock(mutex_);
      filters_.emplace_back(filter, qos);
    }
    try {
      client_.subscribe(filter, qos)->wait_for(std::chrono::seconds(5));
    } catch (const mqtt::exception&) {
    }
  }
  std::vector<Message> take() override {
    std::lock_guard lock(mutex_);
    return std::exchange(inbox_, {});
  }
  int reconnections() const override { return reconnections_; }

 private:
  void resubscribe() {
    std::vector<std::pair<std::string, int>> filters;
    {
      std::lock_guard lock(mutex_);
      filters = filters_;
    }
    for (const auto& [filter, qos] : filters) {
      try {
        client_.subscribe(filter, qos);
      } catch (const mqtt::exception&) {
      }
    }
  }

  std::string broker_;
  mqtt::token_ptr connecting_;
  mqtt::async_client client_;
  mqtt::connect_options options_;
  std::mutex mutex_;
  std::vector<Message> inbox_;
  std::vector<std::pair<std::string, int>> filters_;
  std::atomic<bool> connected_once_{false};
  std::atomic<int> reconnections_{0};
};

}  // namespace

std::unique_ptr<Link> connect_mqtt(const MqttOptions& options) { return std::move(connect_mqtt_all({options}).front()); }

std::vector<std::unique_ptr<Link>> connect_mqtt_all(const std::vector<MqttOptions>& options) {
  std::vector<std::unique_ptr<MqttLink>> links;
  for (const MqttOptions& o : options) links.push_back(std::make_unique<MqttLink>(o));
  for (auto& link : links) link->wait_connected();
  return {std::make_move_iterator(links.begin()), std::make_move_iterator(links.end())};
}

}  // namespace agvroute::vda5050
