"""The one unittest base class with a fresh temporary directory per test, for
every Python test folder (each puts tests/ on sys.path to import it)."""
import os
import tempfile
import unittest


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)
