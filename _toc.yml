# Table of contents of the course book (jupyter-book 1.x, jb-book format).
format: jb-book
root: book/intro
parts:
  - caption: The course
    chapters:
      - file: book/how-to-use
      - file: book/feedback-loop
      - file: book/modelling
      - file: book/s-domain
      - file: book/linearisation
  - caption: Lecture examples
    chapters:
      - file: notebooks/01-cruise-control
      - file: notebooks/02-quarter-car
      - file: notebooks/03-pendulum
      - file: notebooks/04-satellite
      - file: notebooks/05-disk-drive
      - file: notebooks/06-bridged-tee
      - file: notebooks/07-opamp-circuits
      - file: notebooks/08-dc-motor
      - file: notebooks/09-gear-motor
  - caption: Wrap-up
    chapters:
      - file: book/advanced-models
      - file: book/recap
  - caption: For instructors
    chapters:
      - file: book/instructor-guide
