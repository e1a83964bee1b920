#pragma once
// The master control and the virtual AGVs talk through a Link: publish, subscribe, and take
// what has arrived. Two kinds: an MQTT client (vda5050/mqtt_link.hpp, Eclipse Paho) and an
// in-memory hub (vda5050/memory_link.hpp) for tests without a broker. The logic above never
// blocks on the network and runs in one thread: it polls take().
#include <string>
#include <vector>

namespace agvroute::vda5050 {

struct Message {
  std::string topic, payload;
};

// What a client leaves behind when its connection drops (MQTT last will).
struct LastWill {
  std::string topic, payload;
  int qos = 1;
  bool retained = true;
};

class Link {
 public:
  virtual ~Link() = default;
  // False when the message could not be handed over (not connected).
  virtual bool publish(const std::string& topic, const std::string& payload, int qos = 0, bool retained = false) = 0;
  // MQTT topic filter ('+' one level, '#' the rest); kept across reconnections.
  virtual void subscribe(const std::string& filter, int qos = 0) = 0;
  // The messages that have arrived since the last call, in order.
  virtual std::vector<Message> take() = 0;
  // How many times the connection came back after a loss (the owner republishes its state).
  virtual int reconnections() const { return 0; }
};

// Whether `topic` matches the MQTT filter `filter`.
bool topic_matches(const std::string& filter, const std::string& topic);

}  // namespace agvroute::vda5050
