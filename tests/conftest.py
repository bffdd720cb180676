"""Test-session set-up.

``MPLBACKEND=Agg`` is common in CI set-ups, and a notebook kernel started with it does not show
figures unless the notebook switches to the inline backend itself (``teaching.setup_notebook``
does). So that strict nbval proves the notebooks' outputs do not depend on the environment's
backend, the whole session runs with ``MPLBACKEND=Agg``: the notebooks' stored outputs were made
without it (``jupyter nbconvert --execute``), and nbval's kernels inherit this environment.

The BLAS runs on one thread (``OPENBLAS_NUM_THREADS=1``, set before numpy is imported; the
notebooks' kernels inherit it). With two test processes on two cores, OpenBLAS's own threads
would oversubscribe the cores: a batched solve of the discrete track (exercise 06.4's check)
then took 20 s instead of 0.8 s on this machine.

The suite runs on two processes (pytest-xdist, ``-n 2`` in ``pyproject.toml``). Each test file is
one unit of work, so a notebook's cells run in order in one kernel and a module's fixtures are
built once. The browser tests' files are one unit, sent first: they share one JupyterLab, one
Voila and one Chromium for the whole run (``tests/browser.py``), and they spend much of their
time waiting for a server or a kernel, so the other process runs the rest beside them.
"""

import os
import re

import pytest

os.environ["MPLBACKEND"] = "Agg"
for _threads in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_threads, "1")

#: the test files that use the shared servers: one unit of work, on one process (the HTML
#: export's offline test opens files, not servers: it is a unit of its own, in the Chromium of
#: whichever process runs it)
BROWSER_FILES = ("tests/test_browser.py", "tests/test_browser_solutions.py")
BROWSER_UNIT = "browser tests"
#: units with a few long tests, sent right after the browser unit: xdist orders the others by
#: their number of tests, which would leave these for last, run alone at the end
LONG_UNITS = ("tests/test_html_export.py", "tests/test_package.py", "tests/test_grading.py",
              "tests/test_student_edition.py", "tests/test_no_answers.py")


class _Scheduling:
    """pytest-xdist's scheduler: by file, the browser files as one unit, and that unit first,
    then the files of a few long tests (LONG_UNITS)."""

    @staticmethod
    def pytest_xdist_make_scheduler(config, log):
        from xdist.scheduler import LoadFileScheduling

        class Scheduling(LoadFileScheduling):
            def _split_scope(self, nodeid):
                path = nodeid.split("::", 1)[0]
                return BROWSER_UNIT if path in BROWSER_FILES else path

            def _assign_work_unit(self, node):
                for unit in reversed((BROWSER_UNIT, *LONG_UNITS)):  # these first, in this order
                    if unit in self.workqueue:
                        self.workqueue.move_to_end(unit, last=False)
                super()._assign_work_unit(node)

        return Scheduling(config, log)


def pytest_configure(config):
    if config.pluginmanager.hasplugin("xdist"):  # (absent with -p no:xdist)
        config.pluginmanager.register(_Scheduling(), "railvib-scheduling")


@pytest.fixture(scope="session")
def servers(tmp_path_factory):
    """One JupyterLab and one Voila for the whole run (tests/browser.py: SharedServers)."""
    from browser import SharedServers

    shared = SharedServers(tmp_path_factory.mktemp("servers"))
    yield shared
    shared.close()


@pytest.fixture(scope="session")
def chromium_session():
    """One Chromium for the whole run; each test has its own context (``browser``)."""
    from browser import chromium_browser

    with chromium_browser() as chromium:
        yield chromium


@pytest.fixture
def browser(chromium_session):
    """A new browser context (a fresh profile) in the shared Chromium, 1,280 x 1,000 px."""
    from browser import new_context

    context = new_context(chromium_session)
    yield context
    context.close()


@pytest.fixture
def served(servers, request):
    """This test's own folder in the shared servers' folder; its JupyterLab kernels are shut
    down after the test."""
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", request.node.name)[:80]
    folder = servers.folder(name)
    yield folder
    servers.shut_down(folder)
