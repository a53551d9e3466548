#pragma once
// Every file granvdw-sim's XDMF and granvdw-analyze write is written under a
// temporary name in its own directory and renamed over the target only when
// complete, so a failed
// or interrupted run leaves the previous output as it was; and no output may
// replace one of the command's inputs (a trajectory given as -o by mistake).
// A target that is a device or a pipe (/dev/stdout) is written directly.
#include <cstdio>
#include <string>

namespace granvdw::io {

// Marks `path` as an input of the running command: no OutputFile may
// replace it (compared as files, so links and other spellings count).
void protect_input(const std::string& path);
// Throws granvdw::Error naming `output` and the input it is.
void refuse_input_as_output(const std::string& output);

// Flushes stdout and throws granvdw::Error with the system's reason when
// anything written to it was lost (`classify --json > full-disk/report.json`):
// the last step of a program that reports on stdout.
void check_stdout();
// Writes `text` to stdout and flushes it; throws with the system's reason
// ("No space left on device") when it did not get there.
void write_stdout(const std::string& text);

// All outputs of one command, committed together: while a Transaction is
// alive, OutputFile::commit() keeps the finished file under its temporary
// name, and Transaction::commit() renames them all once every one was
// written. A command that fails on its second output (or is interrupted)
// leaves its first target as it was. Two outputs of one command naming one
// file are refused when the second is opened. SIGINT and SIGTERM remove the
// temporaries of a command still writing (install_signal_cleanup).
class Transaction {
 public:
  Transaction();
  ~Transaction();  // without commit(): removes every temporary, targets untouched
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();
};

// SIGINT/SIGTERM: remove the temporaries of unfinished outputs, then die of
// the signal as before (exit status 128 + signal).
void install_signal_cleanup();

class OutputFile {
 public:
  // Creates the (empty) temporary file; throws with the reason when the
  // target is an input or its directory does not take files.
  explicit OutputFile(std::string path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // removes the temporary file unless committed

  const std::string& path() const { return path_; }
  const std::string& temp() const { return temp_; }
  std::FILE* open_stream();  // the temporary file for writing, once

  // Renames the finished temporary file over the target (which must be
  // closed by then); throws with the reason on failure.
  void commit();

 private:
  std::string path_, temp_, final_;          // final_: path_ with a last link resolved
  int fd_ = -1, slot_ = -1;                  // slot_: where a signal handler finds the temporary
  bool committed_ = false, direct_ = false;  // direct_: a device or pipe, no temporary
};

}  // namespace granvdw::io
