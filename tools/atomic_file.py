"""Files the plotting tools write appear whole or not at all, and safely in shared folders.

The content goes to a new temporary file of a random name in the target's folder
(tempfile.mkstemp: O_CREAT | O_EXCL, mode 0600, so a link planted under a guessable name
is never written through), which is renamed over the target once complete; the target
gets the mode a file the user creates gets (0666 less the umask).
"""

import os
import tempfile


def _user_mode():
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def replace_atomically(path, write):
    """write(tmp_path) makes the file at tmp_path; it then replaces `path`."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".stokeslux-tmp-",
                               suffix=os.path.splitext(path)[1])
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, _user_mode())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
