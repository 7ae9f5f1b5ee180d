; IPC-2000 probBLOCKS-4-0: optimal 6.
(define (problem BLOCKS-4-0)
  (:domain BLOCKS)
  (:objects D B A C)
  (:INIT (CLEAR C) (CLEAR A) (CLEAR B) (CLEAR D) (ONTABLE C) (ONTABLE A)
         (ONTABLE B) (ONTABLE D) (HANDEMPTY))
  (:goal (AND (ON D C) (ON C B) (ON B A))))
