# FastMLCA-YOLOv8s (paper section 2.3.2, Figure 5): YOLOv8s with every C2f replaced by
# C2f_Faster (FasterNet blocks) and one MLCA attention layer after SPPF, i.e. after the
# backbone. The layers come from tomato_edge_models.fastmlca, which must be imported before
# ultralytics parses this file. MLCA makes the input a multiple of 160 pixels.
# Keep "yolov8s" in the file name: ultralytics reads the scale from it.

nc: 1 # one class, "stem"; the trainer overrides it from the data set's names
scales: # [depth, width, max_channels]
  s: [0.33, 0.50, 1024]

backbone:
  # [from, repeats, module, args]
  - [-1, 1, Conv, [64, 3, 2]] # 0-P1/2
  - [-1, 1, Conv, [128, 3, 2]] # 1-P2/4
  - [-1, 3, C2f_Faster, [128, True]]
  - [-1, 1, Conv, [256, 3, 2]] # 3-P3/8
  - [-1, 6, C2f_Faster, [256, True]]
  - [-1, 1, Conv, [512, 3, 2]] # 5-P4/16
  - [-1, 6, C2f_Faster, [512, True]]
  - [-1, 1, Conv, [1024, 3, 2]] # 7-P5/32
  - [-1, 3, C2f_Faster, [1024, True]]
  - [-1, 1, SPPF, [1024, 5]] # 9
  - [-1, 1, MLCA, [1024]] # 10 attention after the backbone; arg = SPPF's channels, scaled alike

# YOLOv8 head (FPN + PAN), as ultralytics' yolov8.yaml; every index after SPPF shifts by one for MLCA
head:
  - [-1, 1, nn.Upsample, [None, 2, "nearest"]]
  - [[-1, 6], 1, Concat, [1]] # cat backbone P4
  - [-1, 3, C2f_Faster, [512]] # 13

  - [-1, 1, nn.Upsample, [None, 2, "nearest"]]
  - [[-1, 4], 1, Concat, [1]] # cat backbone P3
  - [-1, 3, C2f_Faster, [256]] # 16 (P3/8-small)

  - [-1, 1, Conv, [256, 3, 2]]
  - [[-1, 13], 1, Concat, [1]] # cat head P4
  - [-1, 3, C2f_Faster, [512]] # 19 (P4/16-medium)

  - [-1, 1, Conv, [512, 3, 2]]
  - [[-1, 10], 1, Concat, [1]] # cat head P5
  - [-1, 3, C2f_Faster, [1024]] # 22 (P5/32-large)

  - [[16, 19, 22], 1, Detect, [nc]] # Detect(P3, P4, P5)
