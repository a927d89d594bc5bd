"""The records of an LCM event log, read as messaging/log_file.cc's LogReader reads them.

A log is untrusted input. The rules are the C++ reader's, record for record (the test
python/test_lcm_eventlog.py runs both over the same crafted logs and compares):
  - a record is: sync word 0xEDA1DA01, event number (int64), timestamp (int64, us),
    channel and data lengths (int32), channel, data; big-endian;
  - bytes where no sync word stands are skipped up to the next sync word, counted;
  - a header with a channel length <= 0 or a negative data length is a bad header: its
    bytes are skipped like garbage;
  - a record whose lengths pass what is left of the file cuts the log short: reading stops;
  - a complete record over the caps (255 channel bytes, 16 MiB of data) is skipped whole;
  - the file ending inside a sync word or a header cuts the log short.

The file is read through one window of WINDOW_BYTES, moved forward only: every byte is
read from the disk once however the records and the garbage between them fall
(`bytes_read` counts them; the resync is linear in the file).
"""

import os
import stat
import struct
from collections import namedtuple

EVENTLOG_MAGIC = b"\xed\xa1\xda\x01"
HEADER = struct.Struct(">4sqqii")  # sync word, event number, timestamp, channel and data lengths
MAX_CHANNEL_BYTES = 255            # LogReadLimits in messaging/log_file.h
MAX_DATA_BYTES = 16 << 20
WINDOW_BYTES = 1 << 16

# One record; `index` counts records in file order from 0 (over-cap ones included), as
# LogRecord::index does; `channel` and `data` are bytes.
Record = namedtuple("Record", "index offset event_number timestamp_us channel data")


class Damage:
    """What was wrong with a log (LogDamage in messaging/log_file.h); all zero: clean."""

    def __init__(self):
        self.skipped_bytes = 0     # bytes between records that are no record
        self.bad_headers = 0       # a sync word followed by impossible lengths
        self.oversize_records = 0  # complete records over a cap, skipped
        self.truncated = False     # the file ends inside a record
        self.first_problem = ""
        self.truncation = ""

    def damaged(self):
        return bool(self.skipped_bytes or self.bad_headers or self.oversize_records
                    or self.truncated)

    def problem(self, text):
        if not self.first_problem:
            self.first_problem = text


def where(index, offset):
    # Records are numbered from 1 for people, as the C++ reader says them.
    return "record %d at byte %d" % (index + 1, offset)


class EventLogReader:
    """Reads the records of the log at `path` (a regular file), in order."""

    def __init__(self, path, max_channel_bytes=MAX_CHANNEL_BYTES, max_data_bytes=MAX_DATA_BYTES):
        self.path = path
        self.max_channel_bytes = max_channel_bytes
        self.max_data_bytes = max_data_bytes
        self.damage = Damage()
        self.bytes_read = 0  # from the disk: the cost, whatever the layout of the log
        # Non-blocking open: a FIFO or device is refused here, not waited on.
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            os.close(fd)
            raise OSError("LCM log \"%s\" is not a regular file" % path)
        os.set_blocking(fd, True)
        self._file = open(fd, "rb", buffering=0)
        self.file_bytes = info.st_size
        self._window = b""
        self._window_at = 0  # file offset of the window's first byte
        self.starts_with_record = self._bytes(0, 4) == EVENTLOG_MAGIC

    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _bytes(self, offset, n):
        """The n bytes at offset (fewer only at the end of the file)."""
        end = offset + n
        if offset < self._window_at or end > self._window_at + len(self._window):
            self._file.seek(offset)
            self._window = self._read_exactly(max(n, WINDOW_BYTES))
            self._window_at = offset
        start = offset - self._window_at
        return self._window[start:start + n]

    def _read_exactly(self, n):
        n = min(n, self.file_bytes - self._file.tell())
        parts, got = [], 0
        while got < n:
            part = self._file.read(n - got)
            if not part:
                raise OSError("reading LCM log \"%s\" failed: it shrank while being read"
                              % self.path)
            parts.append(part)
            got += len(part)
        self.bytes_read += got
        return b"".join(parts)

    def _find_magic(self, start):
        """The offset of the next sync word at or after `start`, or the file's size."""
        while start + 4 <= self.file_bytes:
            window_end = self._window_at + len(self._window)
            if start < self._window_at or start + 4 > window_end:
                self._bytes(start, 4)  # moves the window to `start`
                window_end = self._window_at + len(self._window)
            found = self._window.find(EVENTLOG_MAGIC, start - self._window_at)
            if found >= 0:
                return self._window_at + found
            if window_end >= self.file_bytes:
                break
            start = window_end - 3  # a sync word may straddle two windows
        return self.file_bytes

    def _skip_to_next_magic(self, at):
        following = self._find_magic(at + 1)
        self.damage.skipped_bytes += following - at
        return following

    def _truncated(self, why):
        self.damage.truncated = True
        self.damage.truncation = why
        self.damage.problem(why)

    def records(self):
        """Yields each readable record; self.damage says what was not."""
        at, index = 0, 0
        while at < self.file_bytes:
            left = self.file_bytes - at
            head = self._bytes(at, min(left, HEADER.size))
            if left < 4 and EVENTLOG_MAGIC.startswith(head):
                self._truncated(where(index, at) + ": the file ends inside its sync word")
                return
            if head[:4] != EVENTLOG_MAGIC:
                following = self._skip_to_next_magic(at)
                self.damage.problem("%d byte(s) that are no record at byte %d"
                                    % (following - at, at))
                at = following
                continue
            if left < HEADER.size:
                self._truncated(where(index, at) + ": the file ends inside its header (%d of %d "
                                "bytes)" % (left, HEADER.size))
                return
            _, event_number, timestamp, channel_len, data_len = HEADER.unpack(head)
            if channel_len <= 0 or data_len < 0:
                self.damage.bad_headers += 1
                self.damage.problem(where(index, at) + ": impossible lengths (channel %d, data "
                                    "%d bytes)" % (channel_len, data_len))
                at = self._skip_to_next_magic(at)
                continue
            body = channel_len + data_len
            over_cap = channel_len > self.max_channel_bytes or data_len > self.max_data_bytes
            if body > left - HEADER.size:
                self._truncated(where(index, at) + ": its header promises %d bytes of channel and "
                                "data, the file has %d%s" % (body, left - HEADER.size,
                                " (and it is over the size caps)" if over_cap else ""))
                return
            if over_cap:
                self.damage.oversize_records += 1
                self.damage.problem(where(index, at) + ": %d channel and %d data bytes, over the "
                                    "caps (%d, %d)" % (channel_len, data_len,
                                                       self.max_channel_bytes, self.max_data_bytes))
            else:
                channel = self._bytes(at + HEADER.size, channel_len)
                data = self._bytes(at + HEADER.size + channel_len, data_len)
                yield Record(index, at, event_number, timestamp, channel, data)
            at += HEADER.size + body
            index += 1
