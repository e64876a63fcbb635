"""The sandbox's side: code that runs confined, next to the submission (imported by the fork server)."""
