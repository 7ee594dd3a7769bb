// A pseudo-terminal the rig offers to a host build of the firmware in place of a serial port.
//
// The rig creates the pair and keeps the slave side open itself (in raw mode): a Linux pty
// master reads EIO once the last slave fd closes, so without that a client that closes and
// reopens its port (as drivers do on a reset) would break the wire. The slave's name is
// random (/dev/pts/N), so a symlink at a path the user names points at it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "rig/transport/byte_link.h"

namespace rig::transport {

class PtyLink : public ByteLink {
 public:
  // Creates the pair and the symlink at link_path. A stale symlink there is replaced;
  // anything that is not a symlink is left alone and is an error (kBusy). initial_bit_rate
  // is set on the slave so that bit_rate() has a defined value before any client sets one.
  explicit PtyLink(std::filesystem::path link_path, uint32_t initial_bit_rate = 115200);
  ~PtyLink() override;
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  std::string name() const override { return link_path_.string(); }
  std::size_t read_available(std::span<uint8_t> out) override;
  std::size_t write(std::span<const uint8_t> bytes) override;
  // The rate the client set on the slave (tcsetattr/cfsetospeed on its side): termios
  // settings belong to the slave device, so the rig reads them through its own slave fd.
  uint32_t bit_rate() const override;
  int fd() const override { return master_fd_; }

  // Drops what the rig wrote that no client has read yet. Bytes written while no client has
  // the port open wait in the slave's input queue (the rig holds it open); a real UART with
  // nobody listening loses them, so a device calls this when it wants that behaviour.
  void discard_unread_output();

  // How many clients have the slave open now (the rig's own hold not counted), from the
  // kernel's open and close notices on the slave (inotify); nullopt where they cannot be had
  // (no inotify, or its queue overflowed). Lets a device lose what it sends while nobody
  // listens, as a UART does, instead of leaving it queued for the next client.
  std::optional<int> client_count();

  // The cable pull: closes both sides and removes the symlink. A client holding the slave
  // sees a hang-up. reopen() makes a new pair behind the same symlink path.
  void close();
  void reopen();
  bool is_open() const { return master_fd_ >= 0; }

  // The slave device the symlink points at (/dev/pts/N), empty when closed.
  const std::string& slave_path() const { return slave_path_; }
  const std::filesystem::path& link_path() const { return link_path_; }

 private:
  void open_pair();
  void require_open(const char* what) const;

  std::filesystem::path link_path_;
  uint32_t initial_bit_rate_;
  int master_fd_ = -1;
  int slave_fd_ = -1;
  std::string slave_path_;
  int notify_fd_ = -1;     // inotify on the slave, -1: client counting unavailable
  int clients_open_ = 0;   // opens minus closes seen since the pair was made
};

}  // namespace rig::transport
