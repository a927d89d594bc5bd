"""One CSV file per channel inside an output folder, named safely from untrusted names.

A channel name is any 1 to 255 bytes a log holds ('/', '..', NUL, invalid UTF-8, an
absolute path). Its file name keeps ASCII letters, digits, '_' and '-' and writes every
other byte as %XX (so '%' itself is %25): one path component that is never '.' or '..',
and two channels never get the same name (the encoding is undone byte for byte). A name
that would pass NAME_BYTES, or that would equal another's on a file system that ignores
case, becomes a readable start, '~' and the SHA-256 of the channel (no short name has a
'~'). Files are opened relative to the folder's descriptor without following a symbolic
link: nothing is written outside the folder.
"""

import collections
import csv
import hashlib
import json
import math
import os
import string

SAFE_BYTES = frozenset((string.ascii_letters + string.digits + "_-").encode())
NAME_BYTES = 200          # file name without ".csv", well inside NAME_MAX (255)
HASHED_START_BYTES = 64   # readable start of a long name
MAX_CHANNEL_FILES = 1024  # distinct channels written (messaging/decoder.h counts as many)
MAX_OPEN_FILES = 32


def encoded(channel):
    """`channel` (bytes) with every byte outside SAFE_BYTES as %XX."""
    return "".join(chr(b) if b in SAFE_BYTES else "%%%02X" % b for b in channel)


def hashed(channel):
    return encoded(channel)[:HASHED_START_BYTES] + "~" + hashlib.sha256(channel).hexdigest()


def cell(value):
    if isinstance(value, (list, dict)):
        return json.dumps(value, allow_nan=True)
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    return value


class ChannelFiles:
    """CSV writers for the channels of one log, in folder `out_dir` (created if missing).

    At most MAX_OPEN_FILES are open at a time (the least recently written is closed and
    reopened to append): a log of many channels cannot exhaust the descriptors.
    """

    def __init__(self, out_dir):
        os.makedirs(out_dir, exist_ok=True)
        self._dir_fd = os.open(out_dir, os.O_RDONLY | os.O_DIRECTORY)
        self._channels = {}   # channel -> (file name, field names)
        self._names = {}      # file name, case-folded -> channel
        self._open = collections.OrderedDict()  # channel -> (file, csv writer), oldest first
        self.refused_rows = 0  # rows on channels past MAX_CHANNEL_FILES, not written

    def name_of(self, channel):
        """The file name (without folder) for a new `channel`, distinct from every other's."""
        name = encoded(channel)
        if len(name) > NAME_BYTES or self._names.get(name.lower(), channel) != channel:
            name = hashed(channel)
        if self._names.setdefault(name.lower(), channel) != channel:
            raise RuntimeError("two channels hash to the file name %s" % name)
        return name + ".csv"

    def _opener(self, path, flags):
        return os.open(path, flags | os.O_NOFOLLOW, 0o666, dir_fd=self._dir_fd)

    def _writer(self, channel, name, mode):
        if len(self._open) >= MAX_OPEN_FILES:
            self._open.popitem(last=False)[1][0].close()
        f = open(name, mode, newline="", encoding="utf-8", errors="backslashreplace",
                 opener=self._opener)
        self._open[channel] = (f, csv.writer(f))
        return self._open[channel][1]

    def write(self, channel, row):
        """Appends `row` (a dict) to the channel's file; False if over MAX_CHANNEL_FILES."""
        known = self._channels.get(channel)
        if known is None:
            if len(self._channels) >= MAX_CHANNEL_FILES:
                self.refused_rows += 1
                return False
            known = (self.name_of(channel), list(row.keys()))
            self._channels[channel] = known
            self._writer(channel, known[0], "w").writerow(known[1])
        if channel in self._open:
            self._open.move_to_end(channel)
            writer = self._open[channel][1]
        else:
            writer = self._writer(channel, known[0], "a")
        writer.writerow([cell(row.get(field)) for field in known[1]])
        return True

    @property
    def files(self):
        """channel -> file name, for every channel written."""
        return {channel: name for channel, (name, _) in self._channels.items()}

    def close(self):
        for f, _ in self._open.values():
            f.close()
        self._open.clear()
        os.close(self._dir_fd)
