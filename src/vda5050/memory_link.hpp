#pragma once
// An in-memory message hub standing in for the broker in tests: every client's publications
// are queued and handed to the matching subscribers when the hub delivers, in publication
// order. Retained messages and last wills behave as MQTT's. Single-threaded.
#include <memory>
#include <string>
#include <vector>

#include "vda5050/link.hpp"

namespace agvroute::vda5050 {

class MemoryHub {
 public:
  class Client;
  MemoryHub();
  ~MemoryHub();
  std::unique_ptr<Link> connect(const LastWill* will = nullptr);
  // Hands every queued message to its subscribers; returns how many were delivered.
  int deliver();
  // Drops the connection of the client with this number (0, 1, ... in connect order): its
  // last will is published and it gets nothing more.
  void drop(int client);
  // Every message published so far (topic, payload), the wills included.
  const std::vector<Message>& published() const { return published_; }

 private:
  friend class Client;
  struct Subscriber {
    int client;
    std::string filter;
  };
  void publish(int client, Message message, bool retained);
  std::vector<Client*> clients_;
  std::vector<bool> dropped_;
  std::vector<LastWill> wills_;
  std::vector<bool> has_will_;
  std::vector<Subscriber> subscribers_;
  std::vector<std::pair<int, Message>> queue_;  // (sender, message)
  std::vector<Message> retained_, published_;
};

}  // namespace agvroute::vda5050
